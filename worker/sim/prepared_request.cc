#include "worker/sim/prepared_request.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "worker/sim/metrics/metric.h"

namespace sprung::sim::evaluate_internal {
namespace {

void Fail(EvaluationStatus status, std::string message, CandidateResult* result) {
  result->status = status;
  result->message = std::move(message);
  result->metrics.clear();
  result->series.clear();
}

}  // namespace

CandidateResult PreparedRequestImpl::Evaluate(const Candidate& candidate) const {
  return Evaluate(candidate, ScenarioObserver());
}

CandidateResult PreparedRequestImpl::Evaluate(const Candidate& candidate,
                                              const ScenarioObserver& on_scenario) const {
  const auto start = std::chrono::steady_clock::now();
  CandidateResult result;
  result.candidate_id = candidate.id;
  absl::StatusOr<std::vector<double>> values = plan_.model->Resolve(candidate.parameters);
  if (!values.ok()) {
    Fail(EvaluationStatus::kInvalid, std::string(values.status().message()), &result);
  } else if (plan_.model->dynamic()) {
    EvaluateDynamic(*values, on_scenario, &result);
  } else {
    EvaluateStatic(*values, &result);
  }
  result.sim_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void PreparedRequestImpl::EvaluateStatic(std::span<const double> values,
                                         CandidateResult* result) const {
  std::vector<double> out(plan_.model->info().outputs.size());
  plan_.model->EvaluateStatic(values, out);
  for (const PreparedMetric& m : plan_.metrics) {
    const double v = out[m.output];
    if (!std::isfinite(v)) {
      return Fail(EvaluationStatus::kFailed,
                  absl::StrCat("output ", m.spec.output, " is not finite (", v, ")"), result);
    }
    result->metrics[m.spec.name] = v;
  }
}

void PreparedRequestImpl::EvaluateDynamic(std::span<const double> values,
                                          const ScenarioObserver& on_scenario,
                                          CandidateResult* result) const {
  for (const PreparedScenario& s : plan_.scenarios) {
    if (!s.limit_error.empty()) return Fail(EvaluationStatus::kInvalid, s.limit_error, result);
  }
  std::unique_ptr<DynamicModel> model = plan_.model->Instantiate(values);
  // records[s][k]: samples of plan_.scenarios[s].outputs[k].
  std::vector<std::vector<std::vector<double>>> records(plan_.scenarios.size());
  std::vector<ChannelDrive> drives(model->num_inputs());
  for (size_t si = 0; si < plan_.scenarios.size(); ++si) {
    const PreparedScenario& s = plan_.scenarios[si];
    if (!s.needed) continue;
    for (int j = 0; j < model->num_inputs(); ++j) {
      drives[j].excitation = s.excitations[j].get();
      // The excitations carry the nominal axle delay; a candidate with another wheelbase
      // needs the difference on top.
      const double extra = model->inputs()[j].axle_offset - s.nominal_offsets[j];
      drives[j].delay = s.spec.speed > 0.0 ? extra / s.spec.speed : 0.0;
    }
    SimulationSummary summary = Simulate(*model, drives, s.spec.duration, s.spec.sample_rate,
                                         s.outputs, &records[si], s.solver, s.input_grids.get());
    if (!summary.ok()) {
      return Fail(EvaluationStatus::kFailed,
                  absl::StrCat("scenario '", s.spec.name, "': ", summary.message), result);
    }
    if (on_scenario) on_scenario(static_cast<int>(si) + 1);
  }
  SpectrumCache spectra;  // the bands of one output share its spectrum
  for (const PreparedMetric& m : plan_.metrics) {
    const PreparedScenario& s = plan_.scenarios[m.scenario];
    std::vector<std::span<const double>> inputs;
    for (int r : m.records) inputs.push_back(records[m.scenario][r]);
    absl::StatusOr<double> v = ComputeMetric(m.spec, inputs, s.spec.sample_rate, &spectra);
    if (!v.ok() || !std::isfinite(*v)) {
      std::string why =
          v.ok() ? absl::StrCat("value ", *v, " is not finite") : std::string(v.status().message());
      return Fail(EvaluationStatus::kFailed, absl::StrCat("metric ", m.spec.name, ": ", why),
                  result);
    }
    result->metrics[m.spec.name] = *v;
  }
  for (const PreparedSeries& ps : plan_.series) {
    const PreparedScenario& s = plan_.scenarios[ps.scenario];
    result->series.push_back({s.spec.name, plan_.model->info().outputs[ps.output].name,
                              s.spec.sample_rate, records[ps.scenario][ps.record]});
  }
}

}  // namespace sprung::sim::evaluate_internal
