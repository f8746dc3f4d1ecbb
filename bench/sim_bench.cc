// Section "Simulation": evaluations per second per core and nanoseconds per integration step
// for every vehicle model, and how the cost of one quarter-car evaluation grows with the
// simulated duration and the output rate (least-squares line and R^2).
#include <cmath>
#include <iostream>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "cli/client/proto_file.h"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"
#include "worker/service/prepared_cache.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/solver/solver.h"

namespace sprung::bench {
namespace {

constexpr double kRoadSeconds = 10.0;
constexpr double kOutputHz = 500.0;

// The method the solver chooses for `request`'s first scenario at catalogue defaults, and the
// internal steps one evaluation takes (worker/sim/solver/solver.h).
struct Steps {
  std::string method = "-";
  double count = 0.0;
};
Steps StepsPerEvaluation(const v1::EvaluateRequest& request) {
  const sim::EvaluateInput input = worker::ToSimInput(request);
  auto compiled = sim::CompiledModel::Compile(input.model);
  if (!compiled.ok()) return {};
  auto values = (*compiled)->Resolve({});
  if (!values.ok()) return {};
  const auto model = (*compiled)->Instantiate(*values);
  const sim::ScenarioSpec& s = input.scenarios[0];
  const sim::StepPlan plan = sim::PlanSteps(*model, s.duration, s.sample_rate, {});
  // The default plan is exact steps or RK4, whose step count is known before the run.
  return {std::string(sim::MethodName(plan.method)),
          plan.substeps * static_cast<double>(sim::NumSamples(s.duration, s.sample_rate) - 1)};
}

// Median seconds per evaluation of the request's candidates against one prepared plan.
double SecondsPerEvaluation(const v1::EvaluateRequest& request, int per_run, int runs) {
  auto prepared = sim::Prepare(worker::ToSimInput(request));
  if (!prepared.ok()) {
    Progress(absl::StrCat(request.model().topology(), ": ", prepared.status().message()));
    return NAN;
  }
  const std::vector<sim::Candidate> candidates = worker::ToSimCandidates(request);
  std::vector<double> per_eval;
  for (int r = 0; r < runs; ++r) {
    bool ok = true;
    const double t = CpuSeconds([&] {
      for (int i = 0; i < per_run; ++i) {
        ok = ok && (*prepared)->Evaluate(candidates[i % candidates.size()]).status ==
                       sim::EvaluationStatus::kOk;
      }
    });
    if (!ok) Progress(absl::StrCat(request.model().topology(), ": an evaluation failed"));
    per_eval.push_back(t / per_run);
  }
  return Median(per_eval);
}

}  // namespace

void RunSimulationSection(const SuiteOptions& options) {
  const int runs = options.repetitions;
  std::cout << "### Simulation, one core\n\n"
            << "Each model at its catalogue defaults over " << kRoadSeconds
            << " s of ISO 8608 class C road at 20 m/s, outputs at " << kOutputHz
            << " Hz, one RMS metric; median of " << runs
            << " runs of this thread's CPU time. Method and steps: the solver's choice "
               "(worker/sim/solver/solver.h: exact steps for linear models, RK4 otherwise) "
               "and its internal steps; ns per step = time per evaluation / steps.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const std::string topology :
       {"quarter_car", "half_car", "quarter_car_top_mount", "cab_3dof", "cab_6dof"}) {
    Progress("simulation: " + topology);
    const v1::EvaluateRequest request = RoadRequest(topology, kRoadSeconds, kOutputHz, 8);
    const double seconds = SecondsPerEvaluation(request, options.quick ? 2 : 6, runs);
    const Steps steps = StepsPerEvaluation(request);
    rows.push_back({"`" + topology + "`", Fixed(seconds * 1e3, 2), Fixed(1.0 / seconds, 1),
                    steps.method, absl::StrFormat("%.0f", steps.count),
                    Fixed(seconds / steps.count * 1e9, 1)});
  }
  // Models defined in the spec (docs/models.md): the full vehicle of examples/models/.
  for (const std::string file : {"full_car_7dof.yaml", "full_car_seat_8dof.yaml"}) {
    Progress("simulation: " + file);
    v1::EvaluateRequest request = RoadRequest("", kRoadSeconds, kOutputHz, 8, "body_acc");
    const absl::Status read = cli::ReadMessageFile(
        absl::StrCat(SPRUNG_BENCH_SOURCE_DIR, "/../examples/models/", file),
        request.mutable_model()->mutable_definition());
    if (!read.ok()) {
      std::cerr << read << "\n";
      continue;
    }
    const double seconds = SecondsPerEvaluation(request, options.quick ? 2 : 6, runs);
    const Steps steps = StepsPerEvaluation(request);
    rows.push_back({"`" + request.model().definition().name() + "` (definition)",
                    Fixed(seconds * 1e3, 2), Fixed(1.0 / seconds, 1), steps.method,
                    absl::StrFormat("%.0f", steps.count), Fixed(seconds / steps.count * 1e9, 1)});
  }
  PrintTable({"model", "ms / evaluation", "evaluations / s / core", "method",
              "steps / evaluation", "ns / step"},
             rows);

  // Prepare: what a batch pays without the cache, and what a cache hit costs instead.
  const v1::EvaluateRequest qc = RoadRequest("quarter_car", kRoadSeconds, kOutputHz, 64);
  std::vector<double> prepare, hit;
  worker::PreparedCache cache;
  for (int r = 0; r < runs * 4; ++r) {
    prepare.push_back(CpuSeconds([&] { (void)worker::PrepareRequest(qc, {}); }));
    hit.push_back(CpuSeconds([&] { (void)worker::GetOrPrepareRequest(cache, qc, {}); }));
  }
  hit.erase(hit.begin());  // the first lookup is the miss
  const double eval = SecondsPerEvaluation(qc, 4, runs);
  std::cout << absl::StrFormat(
      "Per batch, quarter car: `Prepare` (validation, model compilation, road synthesis) %.2f ms "
      "= %.0f %% of one evaluation (%.2f ms); a hit in the worker's prepared-request cache "
      "(key encoding and lookup) %.1f us.\n\n",
      Median(prepare) * 1e3, 100.0 * Median(prepare) / eval, eval * 1e3, Median(hit) * 1e6);

  // Cost against duration (10 s at 500 Hz down to 2.5 s, up to 40 s) and against the output
  // rate. The quarter car steps exactly: up to 2 kHz the internal step is hold_step = 5e-4 s
  // whatever the rate, so only the recording grows; above it one step per output interval.
  const std::vector<double> durations =
      options.quick ? std::vector<double>{2.5, 5, 10} : std::vector<double>{2.5, 5, 10, 20, 40};
  const std::vector<double> rates =
      options.quick ? std::vector<double>{500, 10000, 20000, 40000}
                    : std::vector<double>{125, 500, 2000, 10000, 20000, 30000, 40000};
  constexpr double kRateSweepSeconds = 2.5;
  std::vector<double> all_steps, all_ms;
  auto sweep = [&](const std::vector<double>& xs, bool duration, const char* what,
                   const char* unit, double fit_from) {
    std::vector<double> fit_x, fit_ms;
    std::vector<std::vector<std::string>> sweep_rows;
    for (double x : xs) {
      Progress(absl::StrCat("simulation: quarter_car ", what, " ", x));
      const v1::EvaluateRequest r = duration
                                        ? RoadRequest("quarter_car", x, kOutputHz, 4)
                                        : RoadRequest("quarter_car", kRateSweepSeconds, x, 4);
      const double ms = SecondsPerEvaluation(r, options.quick ? 1 : 3, runs) * 1e3;
      const double steps = StepsPerEvaluation(r).count;
      all_steps.push_back(steps);
      all_ms.push_back(ms);
      if (x >= fit_from) {
        fit_x.push_back(x);
        fit_ms.push_back(ms);
      }
      sweep_rows.push_back({absl::StrCat(x, " ", unit), Fixed(ms, 2), absl::StrFormat("%.0f", steps),
                            Fixed(ms * 1e6 / steps, 1)});
    }
    const LinearFit fit = FitLine(fit_x, fit_ms);
    PrintTable({what, "ms / evaluation", "steps", "ns / step"}, sweep_rows);
    std::cout << absl::StrFormat(
        "Least squares over %s >= %g %s: ms = %.4g + %.4g x, R^2 = %.5f.\n\n", what, fit_from,
        unit, fit.intercept, fit.slope, fit.r2);
  };
  std::cout << "Quarter car, cost against simulated duration (outputs at " << kOutputHz
            << " Hz):\n\n";
  sweep(durations, true, "duration", "s", 0.0);
  std::cout << "Quarter car, cost against output rate (" << kRateSweepSeconds
            << " s of road). Exact steps: up to 2 kHz the internal step stays at hold_step = "
               "5e-4 s and only the recording grows; beyond, one step per output interval:\n\n";
  sweep(rates, false, "output rate", "Hz", 2000.0);
  const LinearFit per_step = FitLine(all_steps, all_ms);
  std::cout << absl::StrFormat(
      "All %zu quarter-car points together against their step count: ms = %.4g + %.4g per "
      "1,000 steps, R^2 = %.5f: the cost is linear in the number of integration steps.\n\n",
      all_steps.size(), per_step.intercept, per_step.slope * 1e3, per_step.r2);
}

}  // namespace sprung::bench
