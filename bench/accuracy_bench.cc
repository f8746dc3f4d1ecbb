// Section "Accuracy": how far each model's metrics are from a reference solution under the
// solver's defaults, under adaptive steps at looser and tighter tolerances, and under RK4 at
// its default step, and what each costs. Reference: the same model and road under adaptive
// steps at rtol 1e-12, atol 1e-14; its agreement with RK4 at a 1e-6 s step (a method of
// another order and step sequence) is given beside it, as the reference's own error bound.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "cli/client/proto_file.h"
#include "worker/service/convert.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/solver/linear_step.h"
#include "worker/sim/solver/piecewise_step.h"

namespace sprung::bench {
namespace {

using Method = sim::SolverOptions::Method;

struct Case {
  std::string label;
  v1::EvaluateRequest request;
  bool stiff_rows = false;  // also implicit steps, and adaptive steps without the hand-over
};

// Every output's RMS and the first output's power in three bands, over 10 s of class C road.
v1::EvaluateRequest AccuracyRequest(const std::string& topology, double seconds,
                                    const std::vector<std::string>& outputs) {
  v1::EvaluateRequest request = RoadRequest(topology, seconds, 1000.0, 1, outputs[0]);
  request.clear_metrics();
  for (const std::string& o : outputs) {
    v1::Metric* m = request.add_metrics();
    m->set_output(o);
    m->set_kind("rms");
  }
  for (auto [lo, hi] : {std::pair{0.5, 2.0}, {2.0, 8.0}, {8.0, 20.0}}) {
    v1::Metric* m = request.add_metrics();
    m->set_name(absl::StrCat(outputs[0], "_psd_", lo, "_", hi));
    m->set_output(outputs[0]);
    m->set_kind("psd_band");
    m->set_f_low(lo);
    m->set_f_high(hi);
  }
  return request;
}

std::vector<std::string> OutputNames(const std::string& topology) {
  for (const sim::ModelInfo& m : sim::GetCatalogue().models) {
    if (m.name != topology) continue;
    std::vector<std::string> names;
    for (const sim::OutputInfo& o : m.outputs) names.push_back(o.name);
    return names;
  }
  return {};
}

struct Measured {
  std::map<std::string, double> metrics;
  double seconds = NAN;  // CPU per evaluation
  bool ok = false;
};

Measured Evaluate(const v1::EvaluateRequest& request, const sim::SolverOptions& solver, int runs) {
  Measured out;
  auto prepared = sim::Prepare(worker::ToSimInput(request), {}, solver);
  if (!prepared.ok()) {
    Progress(std::string(prepared.status().message()));
    return out;
  }
  const sim::Candidate candidate = worker::ToSimCandidates(request)[0];
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    sim::CandidateResult result;
    times.push_back(CpuSeconds([&] { result = (*prepared)->Evaluate(candidate); }));
    if (result.status != sim::EvaluationStatus::kOk) {
      Progress(result.message);
      return out;
    }
    out.metrics = result.metrics;
  }
  out.seconds = Median(times);
  out.ok = true;
  return out;
}

// Worst and median |metric - reference| / |reference| over the metrics whose reference is not
// zero (an input channel nobody drives has RMS 0).
std::pair<double, double> RelativeErrors(const Measured& m, const Measured& reference) {
  std::vector<double> errors;
  for (const auto& [name, ref] : reference.metrics) {
    auto it = m.metrics.find(name);
    if (it == m.metrics.end() || ref == 0.0) continue;
    errors.push_back(std::abs(it->second - ref) / std::abs(ref));
  }
  if (errors.empty()) return {NAN, NAN};
  std::sort(errors.begin(), errors.end());
  return {errors.back(), errors[errors.size() / 2]};
}

// The request's model at its defaults, or null.
std::unique_ptr<sim::DynamicModel> DefaultModel(const v1::EvaluateRequest& request) {
  const sim::EvaluateInput input = worker::ToSimInput(request);
  auto compiled = sim::CompiledModel::Compile(input.model);
  if (!compiled.ok()) return nullptr;
  auto values = (*compiled)->Resolve({});
  if (!values.ok()) return nullptr;
  return (*compiled)->Instantiate(*values);
}

// The method the solver plans for the request under `solver`, with the fixed-step methods'
// steps per ms.
std::string PlannedSteps(const v1::EvaluateRequest& request, const sim::SolverOptions& solver) {
  const std::unique_ptr<sim::DynamicModel> model = DefaultModel(request);
  if (model == nullptr) return "-";
  const sim::ScenarioSpec s = worker::ToSimInput(request).scenarios[0];
  const sim::StepPlan plan = sim::PlanSteps(*model, s.duration, s.sample_rate, solver);
  const std::string name(sim::MethodName(plan.method));
  if (plan.method == Method::kAdaptive || plan.method == Method::kImplicit) {
    return absl::StrFormat("%s, rtol %g, atol %g", name, solver.rtol, solver.atol);
  }
  const bool switches = plan.method == Method::kExact && !sim::IsLinearModel(*model);
  return absl::StrFormat("%s, %g per ms%s", name, plan.substeps * s.sample_rate / 1000.0,
                         switches ? ", switches located" : "");
}

// The speed and accuracy the default steps must reach (docs/performance.md).
void RecordTargets(const std::string& label, double worst_error, double per_second) {
  if (label == "`quarter_car`") {
    RecordTarget("quarter car, 10 s class C, 1 kHz, RMS + 3 PSD bands: evaluations / s / core",
                 ">= 5000", per_second, 5000.0, true, 0);
  } else if (label == "`cab_6dof`") {
    RecordTarget("cab_6dof, the same: evaluations / s / core", ">= 500", per_second, 500.0, true,
                 0);
  } else if (label == "`quarter_car` + 3e9 N/m `bump_stop`") {
    RecordTarget("quarter car on a 3e9 N/m bump stop, the same: evaluations / s / core", ">= 1000",
                 per_second, 1000.0, true, 0);
  }
  RecordTarget(label + ": worst metric error at the default steps", "<= 1e-6", worst_error, 1e-6,
               false, 9);
}

std::string Sci(double v) { return std::isfinite(v) ? absl::StrFormat("%.1e", v) : "-"; }

// The section's cases: every built-in vehicle, the quarter car on a soft and on a stiff bump
// stop, and a user-defined full car.
std::vector<Case> AccuracyCases(double seconds) {
  std::vector<Case> cases;
  for (const std::string topology :
       {"quarter_car", "half_car", "cab_3dof", "quarter_car_top_mount", "cab_6dof"}) {
    cases.push_back(
        {"`" + topology + "`", AccuracyRequest(topology, seconds, OutputNames(topology))});
  }
  {
    // The quarter car on the bump stop of the sports car paper (docs/references.md, 004), the
    // nonlinear variant of the linear one.
    v1::EvaluateRequest r = AccuracyRequest("quarter_car", seconds, OutputNames("quarter_car"));
    v1::Connection* c = r.mutable_model()->add_connections();
    c->set_name("suspension");
    v1::ForceElement* stop = c->add_elements();
    stop->set_type("bump_stop");
    stop->set_name("stop");
    cases.push_back({"`quarter_car` + `bump_stop`", r, true});
    // Issue 17's stiff case: a 3e9 N/m stop on the 38 kg wheel's suspension, 5 mm clearances
    // both ways, engaged many times on this road (8.9e3 rad/s while in contact).
    (*stop->mutable_parameters())["k"] = 3e9;
    (*stop->mutable_parameters())["gap_compression"] = 0.005;
    (*stop->mutable_parameters())["gap_rebound"] = 0.005;
    cases.push_back({"`quarter_car` + 3e9 N/m `bump_stop`", r, true});
  }
  {
    v1::EvaluateRequest r = AccuracyRequest(
        "", seconds,
        {"body_acc", "pitch_acc", "roll_acc", "travel_fl", "travel_rr", "tyre_force_fl"});
    const absl::Status read = cli::ReadMessageFile(
        absl::StrCat(SPRUNG_BENCH_SOURCE_DIR, "/../examples/models/full_car_7dof.yaml"),
        r.mutable_model()->mutable_definition());
    if (read.ok()) {
      cases.push_back({"`full_car_7dof` (definition)", r});
    } else {
      std::cerr << read << "\n";
    }
  }

  return cases;
}

}  // namespace

v1::EvaluateRequest AccuracyTargetRequest(const std::string& name, double seconds) {
  for (const Case& c : AccuracyCases(seconds)) {
    if (absl::StrReplaceAll(c.label, {{"`", ""}}) == name) return c.request;
  }
  return AccuracyRequest(name, seconds, OutputNames(name));
}

void RunAccuracySection(const SuiteOptions& options) {
  const double seconds = options.quick ? 2.0 : 10.0;
  std::cout << "### Accuracy\n\n"
            << "Each model at its catalogue defaults over " << seconds
            << " s of ISO 8608 class C road at 20 m/s, outputs at 1 kHz; metrics: the RMS of "
               "every output and the first output's power in 0.5-2, 2-8 and 8-20 Hz. Error: "
               "|metric - reference| / |reference|, worst and median over the metrics; "
               "reference: adaptive steps at rtol 1e-12, atol 1e-14, or for a piecewise-linear "
               "model (a stop of exponent 1) exact steps with located switches at a 1e-5 s "
               "hold step; the next to last column is the reference's worst difference from "
               "RK4 at a 1e-6 s step, the last its worst change when the speed changes by "
               "1e-12 relative (no error below that can be stated). The default method is the "
               "solver's choice "
               "(worker/sim/solver/solver.h): exact steps for linear and piecewise-linear "
               "models, RK4 at its default step otherwise; adaptive rows use atol = 1e-4 "
               "rtol.\n\n";
  const std::vector<Case> cases = AccuracyCases(seconds);

  std::vector<std::vector<std::string>> rows;
  const int runs = options.repetitions;
  for (const Case& c : cases) {
    if (!options.models.empty() && !absl::StrContains(c.label, options.models)) continue;
    Progress("accuracy: " + c.label);
    sim::SolverOptions reference_options;
    const std::unique_ptr<sim::DynamicModel> model = DefaultModel(c.request);
    if (model != nullptr && sim::IsPiecewiseLinearModel(*model)) {
      // Exact between switches: the cubic hold of the road is its only error, O(h^4).
      reference_options.method = Method::kExact;
      reference_options.hold_step = 1e-5;
    } else {
      reference_options.method = Method::kAdaptive;
      reference_options.rtol = 1e-12;
      reference_options.atol = 1e-14;
      reference_options.implicit_when_stiff = false;  // the fifth-order method throughout
    }
    const Measured reference = Evaluate(c.request, reference_options, 1);
    if (!reference.ok) continue;
    sim::SolverOptions fine_rk4;
    fine_rk4.method = Method::kRungeKutta4;
    fine_rk4.max_step = 1e-6;
    const Measured cross_check = Evaluate(c.request, fine_rk4, 1);
    const std::string agreement =
        cross_check.ok ? Sci(RelativeErrors(cross_check, reference).first) : "-";
    // The problem's own conditioning: the reference's metrics after a 1e-12 relative change
    // of the speed, a perturbation far below any error stated here.
    v1::EvaluateRequest nudged = c.request;
    nudged.mutable_scenarios(0)->set_speed(c.request.scenarios(0).speed() * (1.0 + 1e-12));
    const Measured perturbed = Evaluate(nudged, reference_options, 1);
    const std::string conditioning =
        perturbed.ok ? Sci(RelativeErrors(perturbed, reference).first) : "-";
    // The defaults, adaptive steps at three tolerances (the default's among them) and RK4.
    std::vector<std::pair<std::string, sim::SolverOptions>> settings = {{"default", {}}};
    if (c.stiff_rows) {
      for (double hold : {2.5e-4, 1e-4}) {
        sim::SolverOptions s;
        s.method = Method::kExact;
        s.hold_step = hold;
        settings.push_back({"exact", s});
      }
    }
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
      sim::SolverOptions s;
      s.method = Method::kAdaptive;
      s.rtol = rtol;
      s.atol = rtol * 1e-4;
      settings.push_back({"adaptive", s});
    }
    sim::SolverOptions rk4;
    rk4.method = Method::kRungeKutta4;
    settings.push_back({"RK4", rk4});
    if (c.stiff_rows) {
      for (double rtol : {1e-6, 1e-8}) {
        sim::SolverOptions s;
        s.method = Method::kImplicit;
        s.rtol = rtol;
        s.atol = rtol * 1e-4;
        settings.push_back({"implicit", s});
      }
      sim::SolverOptions explicit_only;
      explicit_only.method = Method::kAdaptive;
      explicit_only.implicit_when_stiff = false;
      explicit_only.rtol = 1e-6;
      explicit_only.atol = 1e-10;
      settings.push_back({"adaptive, no hand-over", explicit_only});
    }
    for (const auto& [name, solver] : settings) {
      const Measured m = Evaluate(c.request, solver, runs);
      if (!m.ok) continue;
      const auto [worst, median] = RelativeErrors(m, reference);
      if (name == "default" && !options.quick) RecordTargets(c.label, worst, 1.0 / m.seconds);
      rows.push_back({c.label, name, PlannedSteps(c.request, solver), Sci(worst), Sci(median),
                      Fixed(m.seconds * 1e3, 3), Fixed(1.0 / m.seconds, 0), agreement,
                      conditioning});
    }
  }
  PrintTable({"model", "setting", "method", "worst metric error", "median", "ms / evaluation",
              "evaluations / s / core", "reference against RK4 at 1e-6 s",
              "reference after a 1e-12 change of speed"},
             rows);
}

}  // namespace sprung::bench
