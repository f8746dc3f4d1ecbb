// Prepare(): request-level validation and the one-off work (model compilation, excitations),
// producing the immutable Plan that prepared_request.cc evaluates candidates against.
#include "worker/sim/evaluate.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "worker/sim/metrics/metric.h"
#include "worker/sim/prepared_request.h"
#include "worker/sim/solver/solver_settings.h"

namespace sprung::sim {
namespace {

using evaluate_internal::Plan;
using evaluate_internal::PreparedMetric;
using evaluate_internal::PreparedScenario;
using evaluate_internal::PreparedSeries;

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// Index of `output` in the scenario's recorded outputs, adding it when new.
int RecordIndex(PreparedScenario& s, int output) {
  auto it = std::find(s.outputs.begin(), s.outputs.end(), output);
  if (it != s.outputs.end()) return static_cast<int>(it - s.outputs.begin());
  s.outputs.push_back(output);
  return static_cast<int>(s.outputs.size()) - 1;
}

// Input channels (and their axle offsets) at the request's base parameter values (falling back
// to the catalogue defaults when a fixed value is out of range: every candidate then fails on
// that value anyway).
std::vector<InputChannel> NominalInputs(const CompiledModel& model) {
  absl::StatusOr<std::vector<double>> values = model.Resolve({});
  if (!values.ok()) {
    values = std::vector<double>();
    for (const ParameterInfo& p : model.parameters()) values->push_back(p.default_value);
  }
  return model.Instantiate(*values)->inputs();
}

std::vector<double> Offsets(const std::vector<InputChannel>& inputs) {
  std::vector<double> offsets;
  for (const InputChannel& in : inputs) offsets.push_back(in.axle_offset);
  return offsets;
}

absl::Status PrepareScenario(const ScenarioSpec& spec, int index, const CompiledModel& model,
                             const std::vector<InputChannel>& inputs, const Limits& limits,
                             const SolverOptions& solver, PreparedScenario* out) {
  const std::string field = absl::StrCat("scenarios[", index, "]");
  if (!PositiveFinite(spec.duration)) {
    return FieldError(field + ".duration",
                      absl::StrCat("must be positive and finite (got ", spec.duration, " s)"));
  }
  if (!PositiveFinite(spec.sample_rate)) {
    return FieldError(field + ".sample_rate",
                      absl::StrCat("must be positive and finite (got ", spec.sample_rate, " Hz)"));
  }
  if (!std::isfinite(spec.speed) || spec.speed < 0.0) {
    return FieldError(field + ".speed",
                      absl::StrCat("must be finite and >= 0 (got ", spec.speed, " m/s)"));
  }
  for (const auto& [channel, excitation] : spec.channels) {
    if (model.InputIndex(channel) < 0) {
      return FieldError(
          absl::StrCat(field, ".channels.", channel),
          absl::StrCat("unknown input channel '", channel, "' of model ", model.name(), " ",
                       text::KnownNamesHint(channel, model.info().input_channels)));
    }
  }
  SPRUNG_ASSIGN_OR_RETURN(out->solver, ResolveSolver(spec.solver, solver, field + ".solver"));
  out->spec = spec;
  const std::vector<double> offsets = Offsets(inputs);
  out->nominal_offsets = offsets;
  const double samples = spec.duration * spec.sample_rate;
  if (spec.duration > limits.max_duration) {
    out->limit_error = absl::StrFormat("%s.duration = %g s exceeds the limit of %g s", field,
                                       spec.duration, limits.max_duration);
  } else if (spec.sample_rate > limits.max_sample_rate) {
    out->limit_error = absl::StrFormat("%s.sample_rate = %g Hz exceeds the limit of %g Hz", field,
                                       spec.sample_rate, limits.max_sample_rate);
  } else if (samples > limits.max_samples) {
    out->limit_error =
        absl::StrFormat("%s: %g samples (duration * sample_rate) exceed the limit of %g", field,
                        samples, limits.max_samples);
  }
  if (!out->limit_error.empty()) return absl::OkStatus();
  // Only within the limits: an absurd duration * rate (1e132 samples) does not fit the
  // integer count (found by fuzz/evaluate, docs/reliability.md).
  out->samples = NumSamples(spec.duration, spec.sample_rate);

  const std::vector<std::string>& channels = model.info().input_channels;
  for (size_t j = 0; j < channels.size(); ++j) {
    auto it = spec.channels.find(channels[j]);
    const bool own = it != spec.channels.end();
    // A channel the common road excitation does not drive stays at rest unless given its own.
    static const ExcitationSpec kAtRest{"step", {{"height", 0.0}}, "", {}, {}};
    ExcitationSpec excitation =
        own ? it->second : (inputs[j].takes_common_excitation ? spec.excitation : kAtRest);
    // A right-track channel gets the right-hand track of the common road (iso8608.cc).
    if (!own && inputs[j].right_track && excitation.type == "iso8608") {
      excitation.parameters["track"] = 1.0;
    }
    const std::string efield =
        own ? absl::StrCat(field, ".channels.", channels[j]) : field + ".excitation";
    if (excitation.type.empty()) {
      return FieldError(efield + ".type", absl::StrCat("empty; input channel '", channels[j],
                                                       "' needs an excitation"));
    }
    SPRUNG_ASSIGN_OR_RETURN(
        std::unique_ptr<Excitation> e,
        MakeExcitation(excitation, spec.speed, spec.duration, offsets[j], efield));
    out->excitations.push_back(std::move(e));
  }
  return absl::OkStatus();
}

// Resolves a metric's or series' scenario: empty means the only one.
absl::StatusOr<int> ScenarioIndex(const std::string& name, const Plan& plan,
                                  const std::string& field) {
  if (name.empty()) {
    if (plan.scenarios.size() == 1) return 0;
    return FieldError(field, "required when the request has several scenarios");
  }
  std::vector<std::string> known;
  for (size_t i = 0; i < plan.scenarios.size(); ++i) {
    if (plan.scenarios[i].spec.name == name) return static_cast<int>(i);
    known.push_back(plan.scenarios[i].spec.name);
  }
  return FieldError(field, text::UnknownNameMessage("scenario", name, known));
}

absl::StatusOr<int> OutputIndex(const std::string& output, const CompiledModel& model,
                                const std::string& field) {
  const int index = model.OutputIndex(output);
  if (index < 0) {
    return FieldError(field, absl::StrCat("unknown output '", output, "' of model ", model.name(),
                                          " ", text::KnownNamesHint(output, model.OutputNames())));
  }
  return index;
}

absl::Status PrepareStaticMetrics(const EvaluateInput& input, Plan* plan) {
  const CompiledModel& model = *plan->model;
  if (!input.scenarios.empty()) {
    return FieldError("scenarios",
                      absl::StrCat("static model ", model.name(), " takes no scenarios"));
  }
  if (!input.series.empty()) {
    return FieldError("series", absl::StrCat("static model ", model.name(), " has no time series"));
  }
  std::vector<MetricSpec> metrics = input.metrics;
  // Without metrics a static model reports every output under its own name.
  if (metrics.empty()) {
    for (const OutputInfo& o : model.info().outputs) {
      MetricSpec m;
      m.output = o.name;
      m.kind = "value";
      metrics.push_back(std::move(m));
    }
  }
  std::set<std::string> names;
  for (size_t i = 0; i < metrics.size(); ++i) {
    const std::string field = absl::StrCat("metrics[", i, "]");
    PreparedMetric m{metrics[i]};
    if (!m.spec.scenario.empty()) {
      return FieldError(field + ".scenario",
                        absl::StrCat("static model ", model.name(), " has no scenarios"));
    }
    if (m.spec.kind != "value") {
      return FieldError(field + ".kind",
                        absl::StrCat("static model ", model.name(),
                                     " supports only kind 'value' (got '", m.spec.kind, "')"));
    }
    SPRUNG_ASSIGN_OR_RETURN(m.output, OutputIndex(m.spec.output, model, field + ".output"));
    if (m.spec.name.empty()) m.spec.name = m.spec.output;
    if (!names.insert(m.spec.name).second) {
      return FieldError(field + ".name", absl::StrCat("duplicate metric name '", m.spec.name, "'"));
    }
    plan->metrics.push_back(std::move(m));
  }
  return absl::OkStatus();
}

absl::Status PrepareDynamic(const EvaluateInput& input, const Limits& limits, Plan* plan) {
  const CompiledModel& model = *plan->model;
  if (input.scenarios.empty()) {
    return FieldError("scenarios",
                      absl::StrCat("dynamic model ", model.name(), " needs at least one scenario"));
  }
  const std::vector<InputChannel> inputs = NominalInputs(model);
  std::set<std::string> scenario_names;
  for (size_t i = 0; i < input.scenarios.size(); ++i) {
    const std::string& name = input.scenarios[i].name;
    const std::string field = absl::StrCat("scenarios[", i, "].name");
    if (name.empty()) return FieldError(field, "empty");
    if (!scenario_names.insert(name).second) {
      return FieldError(field, absl::StrCat("duplicate '", name, "'"));
    }
    PreparedScenario s;
    SPRUNG_RETURN_IF_ERROR(
        PrepareScenario(input.scenarios[i], static_cast<int>(i), model, inputs, limits,
                        plan->solver, &s));
    plan->scenarios.push_back(std::move(s));
  }
  std::set<std::string> metric_names;
  for (size_t i = 0; i < input.metrics.size(); ++i) {
    const std::string field = absl::StrCat("metrics[", i, "]");
    PreparedMetric m{input.metrics[i]};
    SPRUNG_ASSIGN_OR_RETURN(m.scenario, ScenarioIndex(m.spec.scenario, *plan, field + ".scenario"));
    // Most kinds read one output; total_value reads three ("x,y,z").
    std::vector<int> outputs;
    for (const std::string& name : MetricOutputs(m.spec)) {
      SPRUNG_ASSIGN_OR_RETURN(const int o, OutputIndex(name, model, field + ".output"));
      outputs.push_back(o);
    }
    m.output = outputs[0];
    PreparedScenario& s = plan->scenarios[m.scenario];
    m.spec.scenario = s.spec.name;
    SPRUNG_RETURN_IF_ERROR(ValidateMetric(m.spec, s.spec.sample_rate, s.spec.duration, field));
    if (m.spec.name.empty()) {
      m.spec.name = absl::StrCat(m.spec.scenario, "/", m.spec.output, "/", m.spec.kind);
    }
    if (!metric_names.insert(m.spec.name).second) {
      return FieldError(field + ".name", absl::StrCat("duplicate metric name '", m.spec.name, "'"));
    }
    for (const int o : outputs) m.records.push_back(RecordIndex(s, o));
    m.record = m.records[0];
    s.needed = true;
    plan->metrics.push_back(std::move(m));
  }
  for (size_t i = 0; i < input.series.size(); ++i) {
    const std::string field = absl::StrCat("series[", i, "]");
    PreparedSeries ps;
    SPRUNG_ASSIGN_OR_RETURN(ps.scenario,
                            ScenarioIndex(input.series[i].scenario, *plan, field + ".scenario"));
    SPRUNG_ASSIGN_OR_RETURN(ps.output,
                            OutputIndex(input.series[i].output, model, field + ".output"));
    PreparedScenario& s = plan->scenarios[ps.scenario];
    ps.record = RecordIndex(s, ps.output);
    s.needed = true;
    plan->series.push_back(ps);
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<PreparedRequest>> Prepare(const EvaluateInput& input,
                                                         const Limits& limits,
                                                         const SolverOptions& solver) {
  Plan plan;
  plan.solver = solver;
  SPRUNG_ASSIGN_OR_RETURN(plan.model, CompiledModel::Compile(input.model));
  if (plan.model->dynamic()) {
    SPRUNG_RETURN_IF_ERROR(PrepareDynamic(input, limits, &plan));
  } else {
    SPRUNG_RETURN_IF_ERROR(PrepareStaticMetrics(input, &plan));
  }
  return std::make_unique<evaluate_internal::PreparedRequestImpl>(std::move(plan));
}

}  // namespace sprung::sim
