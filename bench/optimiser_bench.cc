// Section "Optimisers at small budgets": Bayesian optimisation against Optuna's TPE
// (bench/optuna_tpe.py, Debian's python3-optuna, driven a trial at a time so it is evaluated
// by the same code), MIGA and random search at equal budgets on Branin, Hartmann-6 and the
// quarter-car comfort study (examples/quarter-car-bayesian.yaml, simulated in this process);
// hypervolume on ZDT1 and on the two-objective quarter car (comfort and road holding) against
// NSGA-II at ten times the budget; and the time one Ask takes as the points grow. Every run is
// seeded (seeds 1..n), and each figure is the mean over the seeds of the best value found
// within the budget.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "bench/bench_util.h"
#include "bench/line_process.h"
#include "bench/sections.h"
#include "cli/client/proto_file.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/bayesian/bayesian.h"
#include "coordinator/algorithms/bayesian/test_problems.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/algorithms/nsga2.h"
#include "coordinator/algorithms/pareto.h"
#include "coordinator/algorithms/variables.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/scoring.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::bench {
namespace {

using coordinator::Algorithm;
using coordinator::CandidatePoint;
using coordinator::PointResult;
using coordinator::bayesian_test::TestProblem;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Evaluates a whole batch at once (the quarter car simulates its batch on two threads).
using BatchEvaluator = std::function<std::vector<PointResult>(const std::vector<CandidatePoint>&)>;

struct Benchmark {
  std::string name;
  coordinator::Problem problem;
  BatchEvaluator evaluate;
  double optimum = NAN;  // known minimum; NaN: regret against the best any method found
};

BatchEvaluator PointwiseEvaluator(const TestProblem& p) {
  return [p](const std::vector<CandidatePoint>& batch) {
    std::vector<PointResult> out;
    for (const CandidatePoint& c : batch) out.push_back(EvaluateCandidate(p, c));
    return out;
  };
}

bool Feasible(const PointResult& r) {
  if (!r.ok) return false;
  for (double v : r.violations) {
    if (v > 0.0) return false;
  }
  return true;
}

// The best feasible objective after each evaluation, `budget` entries (the last repeated if
// the algorithm stopped early). `ask_seconds` (may be null) gets, per Ask, the points told
// before it and its wall time.
std::vector<double> Trace(Algorithm& a, const Benchmark& b, int budget,
                          std::vector<std::pair<int, double>>* ask_seconds = nullptr) {
  std::vector<double> trace;
  double best = kInf;
  while (!a.Done() && static_cast<int>(trace.size()) < budget) {
    const int told = static_cast<int>(trace.size());
    std::vector<CandidatePoint> batch;
    const double t = TimeSeconds([&] { batch = a.Ask(); });
    if (ask_seconds != nullptr) ask_seconds->push_back({told, t});
    std::vector<PointResult> results = b.evaluate(batch);
    for (size_t i = 0; i < batch.size(); ++i) results[i].id = batch[i].id;
    if (!a.Tell(results).ok()) break;
    for (const PointResult& r : results) {
      if (Feasible(r)) best = std::min(best, r.objectives[0]);
      trace.push_back(best);
    }
  }
  trace.resize(budget, best);
  return trace;
}

std::vector<double> BayesianTrace(const Benchmark& b, int budget, uint64_t seed,
                                  std::vector<std::pair<int, double>>* ask_seconds = nullptr) {
  coordinator::BayesianOptions o;
  o.max_evaluations = budget;
  o.seed = seed;
  auto a = coordinator::BayesianOptimizer::Create(b.problem, o);
  if (!a.ok()) return std::vector<double>(budget, NAN);
  return Trace(**a, b, budget, ask_seconds);
}

// MIGA with Isight's operators on 2 islands of 10, as many generations as the budget holds.
std::vector<double> MigaTrace(const Benchmark& b, int budget, uint64_t seed) {
  coordinator::MigaOptions o;
  o.num_islands = 2;
  o.subpopulation_size = 10;
  o.generations = std::max(1, budget / 20);
  o.constraint_handling = coordinator::ConstraintHandling::kFeasibility;
  o.seed = seed;
  auto a = coordinator::Miga::Create(b.problem, o);
  if (!a.ok()) return std::vector<double>(budget, NAN);
  return Trace(**a, b, budget);
}

std::vector<double> RandomTrace(const Benchmark& b, int budget, uint64_t seed) {
  Random rng(seed);
  std::vector<CandidatePoint> batch(budget);
  for (int k = 0; k < budget; ++k) {
    batch[k].id = k;
    batch[k].x = coordinator::RandomPoint(b.problem.variables, rng);
  }
  std::vector<double> trace;
  double best = kInf;
  for (const PointResult& r : b.evaluate(batch)) {
    if (Feasible(r)) best = std::min(best, r.objectives[0]);
    trace.push_back(best);
  }
  return trace;
}

// Optuna's TPE on `b`, one trial at a time (bench/optuna_tpe.py): the best feasible value
// after each evaluation; empty when Optuna cannot be run (the reason is printed).
std::vector<double> TpeTrace(const Benchmark& b, int budget, uint64_t seed, std::string* version) {
  std::vector<std::string> argv = {"/usr/bin/python3",
                                   absl::StrCat(SPRUNG_BENCH_SOURCE_DIR, "/optuna_tpe.py"),
                                   absl::StrCat(seed), absl::StrCat(budget)};
  for (const coordinator::Variable& v : b.problem.variables) {
    argv.push_back(absl::StrFormat("%.17g:%.17g", v.lower, v.upper));
  }
  auto fail = [](const absl::Status& why) {
    Progress(absl::StrCat("optimisers: no TPE figures: ", why.message()));
    return std::vector<double>{};
  };
  absl::StatusOr<std::unique_ptr<LineProcess>> tpe = LineProcess::Start(argv);
  if (!tpe.ok()) return fail(tpe.status());
  absl::StatusOr<std::string> header = (*tpe)->ReadLine();
  if (!header.ok() || !absl::StartsWith(*header, "optuna ")) {
    return fail(absl::InternalError("optuna_tpe.py did not start (is python3-optuna installed?)"));
  }
  *version = header->substr(7);
  std::vector<double> trace;
  double best = kInf;
  for (int k = 0; k < budget; ++k) {
    absl::StatusOr<std::string> line = (*tpe)->ReadLine();
    if (!line.ok()) return fail(line.status());
    CandidatePoint c{k, 0, 0, {}};
    for (absl::string_view field : absl::StrSplit(*line, ' ', absl::SkipEmpty())) {
      double v = 0.0;
      if (!absl::SimpleAtod(field, &v)) return fail(absl::InternalError("TPE sent " + *line));
      c.x.push_back(v);
    }
    if (c.x.size() != b.problem.variables.size()) {
      return fail(absl::InternalError("TPE sent " + *line));
    }
    const PointResult r = b.evaluate({c})[0];
    double violation = 0.0;
    for (double v : r.violations) violation += v;
    const absl::Status told = (*tpe)->WriteLine(
        r.ok ? absl::StrFormat("ok %.17g %.17g", r.objectives[0], violation) : "fail");
    if (!told.ok()) return fail(told);
    if (Feasible(r)) best = std::min(best, r.objectives[0]);
    trace.push_back(best);
  }
  return trace;
}

// The quarter-car study of examples/quarter-car-bayesian.yaml, simulated on two threads; with
// `road_holding`, tyre force RMS (the road-holding measure, minimised) is a second objective.
absl::StatusOr<Benchmark> QuarterCar(bool road_holding) {
  v1::StudySpec spec;
  SPRUNG_RETURN_IF_ERROR(cli::ReadMessageFile(
      absl::StrCat(SPRUNG_BENCH_SOURCE_DIR, "/../examples/quarter-car-bayesian.yaml"), &spec));
  if (road_holding) {
    v1::Objective* o = spec.add_objectives();
    *o = spec.objectives(0);
    o->set_name("road_holding");
    o->mutable_metric()->set_output("tyre_force");
  }
  SPRUNG_ASSIGN_OR_RETURN(std::shared_ptr<coordinator::StudyPlan> plan,
                          coordinator::BuildStudyPlan(spec, "bench"));
  auto evaluator = std::make_shared<coordinator::InProcessEvaluator>(2);
  Benchmark b;
  b.name = road_holding ? "quarter car, comfort and road holding" : "quarter-car comfort (m/s^2)";
  b.problem = plan->problem;
  b.evaluate = [plan, evaluator](const std::vector<CandidatePoint>& batch) {
    std::vector<sim::Candidate> candidates(batch.size());
    for (size_t i = 0; i < batch.size(); ++i) {
      candidates[i].id = std::to_string(i);
      for (size_t v = 0; v < plan->problem.variables.size(); ++v) {
        candidates[i].parameters[plan->problem.variables[v].name] = batch[i].x[v];
      }
    }
    const coordinator::ObjectiveScaling scaling(plan->objectives, {});
    std::vector<PointResult> out(batch.size());
    auto outcomes = evaluator->Evaluate({"bench", plan->input}, candidates, {});
    for (size_t i = 0; i < batch.size(); ++i) {
      out[i].ok = false;
      if (!outcomes.ok()) continue;
      const sim::CandidateResult& r = (*outcomes)[i].result;
      if (r.status == sim::EvaluationStatus::kOk) {
        out[i] = coordinator::ScoreMetrics(*plan, scaling, r.metrics).result;
      }
    }
    return out;
  };
  return b;
}

double MeanAt(const std::vector<std::vector<double>>& traces, int budget) {
  std::vector<double> v;
  for (const auto& t : traces) v.push_back(t[budget - 1]);
  return Mean(v);
}

// Regret rows at each budget for one benchmark (and the target against TPE at 100);
// returns the Bayesian traces.
std::vector<std::vector<double>> RegretRows(const Benchmark& b, const std::vector<int>& budgets,
                                            int seeds, std::vector<std::vector<std::string>>* rows,
                                            std::string* tpe_version) {
  const int budget = budgets.back();
  std::vector<std::vector<double>> bo, miga, random, tpe;
  for (int s = 1; s <= seeds; ++s) {
    Progress(absl::StrCat("optimisers: ", b.name, " seed ", s));
    bo.push_back(BayesianTrace(b, budget, s));
    miga.push_back(MigaTrace(b, budget, s));
    random.push_back(RandomTrace(b, budget, s));
    std::vector<double> t = TpeTrace(b, budget, s, tpe_version);
    if (!t.empty()) tpe.push_back(std::move(t));
  }
  if (static_cast<int>(tpe.size()) != seeds) tpe.clear();  // a mean over every seed or none
  double reference = b.optimum;
  if (std::isnan(reference)) {
    reference = kInf;
    using Traces = std::vector<std::vector<double>>;
    for (const Traces* set : std::initializer_list<const Traces*>{&bo, &miga, &random, &tpe}) {
      for (const auto& t : *set) reference = std::min(reference, t.back());
    }
  }
  for (int n : budgets) {
    const double bo_regret = MeanAt(bo, n) - reference;
    const double tpe_regret = tpe.empty() ? NAN : MeanAt(tpe, n) - reference;
    rows->push_back({b.name, std::to_string(n), absl::StrFormat("%.4g", bo_regret),
                     tpe.empty() ? "-" : absl::StrFormat("%.4g", tpe_regret),
                     absl::StrFormat("%.4g", MeanAt(miga, n) - reference),
                     absl::StrFormat("%.4g", MeanAt(random, n) - reference)});
    if (n == 100 && !tpe.empty()) {
      RecordTarget(absl::StrCat("Bayesian mean regret at 100 evaluations, ", b.name),
                   absl::StrFormat("below TPE's %.4g", tpe_regret), bo_regret, tpe_regret,
                   /*higher_is_better=*/false, 4);
    }
  }
  return bo;
}

// Per evaluation of `a` on `b` in order, at most `budget`: its objectives when feasible.
using Evaluated = std::vector<std::optional<std::vector<double>>>;

Evaluated EvaluateRun(Algorithm& a, const Benchmark& b, int budget) {
  Evaluated out;
  while (!a.Done() && static_cast<int>(out.size()) < budget) {
    const std::vector<CandidatePoint> batch = a.Ask();
    std::vector<PointResult> results = b.evaluate(batch);
    for (size_t i = 0; i < batch.size(); ++i) results[i].id = batch[i].id;
    if (!a.Tell(results).ok()) break;
    for (const PointResult& r : results) {
      if (static_cast<int>(out.size()) == budget) break;
      out.push_back(Feasible(r) ? std::optional(r.objectives) : std::nullopt);
    }
  }
  return out;
}

std::vector<std::vector<double>> FeasibleAmongFirst(const Evaluated& run, size_t n) {
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < std::min(n, run.size()); ++i) {
    if (run[i].has_value()) out.push_back(*run[i]);
  }
  return out;
}

// Two-objective hypervolume rows: Bayesian at each budget (the first n evaluations of one run
// at the largest budget, which are what a run of budget n proposes) against NSGA-II at ten
// times it (population budget / 5, 50 generations). Both are scored on every feasible point
// they evaluated, not on NSGA-II's last population alone. `reference` unset: the worst value
// of each objective over every run's non-dominated points, plus 10 % of its range.
std::vector<std::vector<std::string>> HypervolumeRows(
    const Benchmark& b, const std::vector<int>& budgets, int seeds,
    std::optional<std::vector<double>> reference) {
  const int largest = budgets.back();
  std::vector<Evaluated> bo(seeds);
  std::vector<std::vector<Evaluated>> nsga(budgets.size(), std::vector<Evaluated>(seeds));
  for (int s = 1; s <= seeds; ++s) {
    Progress(absl::StrCat("optimisers: ", b.name, " hypervolume, seed ", s));
    coordinator::BayesianOptions o;
    o.max_evaluations = largest;
    o.seed = s;
    auto a = coordinator::BayesianOptimizer::Create(b.problem, o);
    if (a.ok()) bo[s - 1] = EvaluateRun(**a, b, largest);
    for (size_t k = 0; k < budgets.size(); ++k) {
      coordinator::Nsga2Options no;
      no.population_size = budgets[k] / 5;
      no.generations = 50;
      no.seed = s;
      auto n = coordinator::Nsga2::Create(b.problem, no);
      if (n.ok()) nsga[k][s - 1] = EvaluateRun(**n, b, budgets[k] * 10);
    }
  }
  if (!reference.has_value()) {
    std::vector<double> lo(2, kInf), hi(2, -kInf);
    auto widen = [&](const Evaluated& run) {
      for (const auto& p : coordinator::NonDominated(FeasibleAmongFirst(run, run.size()))) {
        for (int j = 0; j < 2; ++j) {
          lo[j] = std::min(lo[j], p[j]);
          hi[j] = std::max(hi[j], p[j]);
        }
      }
    };
    for (const Evaluated& run : bo) widen(run);
    for (const auto& per_budget : nsga) {
      for (const Evaluated& run : per_budget) widen(run);
    }
    reference = std::vector<double>{hi[0] + 0.1 * (hi[0] - lo[0]), hi[1] + 0.1 * (hi[1] - lo[1])};
  }
  auto hv = [&](const std::vector<std::vector<double>>& points) {
    auto v = coordinator::Hypervolume(points, *reference);
    return v.ok() ? *v : NAN;
  };
  std::vector<std::vector<std::string>> rows;
  for (size_t k = 0; k < budgets.size(); ++k) {
    std::vector<double> bo_hv, nsga_hv;
    for (int s = 0; s < seeds; ++s) {
      bo_hv.push_back(hv(FeasibleAmongFirst(bo[s], budgets[k])));
      nsga_hv.push_back(hv(FeasibleAmongFirst(nsga[k][s], budgets[k] * 10)));
    }
    rows.push_back({b.name, absl::StrFormat("(%.4g, %.4g)", (*reference)[0], (*reference)[1]),
                    std::to_string(budgets[k]), absl::StrFormat("%.6g", Mean(bo_hv)),
                    std::to_string(budgets[k] * 10), absl::StrFormat("%.6g", Mean(nsga_hv))});
  }
  return rows;
}

}  // namespace

void RunOptimiserSection(const SuiteOptions& options) {
  const int seeds = options.quick ? 3 : 10;
  const std::vector<int> budgets =
      options.quick ? std::vector<int>{20, 50, 100} : std::vector<int>{20, 50, 100, 200};
  std::cout << "## Optimisers at small budgets\n\n"
            << "Mean simple regret (best value found minus the optimum) over seeds 1-" << seeds
            << "; Bayesian with its default options, one point per Ask; MIGA on 2 islands of 10 "
               "(budget / 20 generations); TPE is Optuna's default sampler. The quarter car's "
               "regret is against the best comfort any method reached.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::string tpe_version = "not installed";
  {
    const TestProblem p = coordinator::bayesian_test::BraninProblem();
    RegretRows({"Branin", p.problem, PointwiseEvaluator(p), 0.397887}, budgets, seeds, &rows,
               &tpe_version);
  }
  {
    const TestProblem p = coordinator::bayesian_test::Hartmann6Problem();
    RegretRows({"Hartmann-6", p.problem, PointwiseEvaluator(p), -3.32237}, budgets, seeds, &rows,
               &tpe_version);
  }
  absl::StatusOr<Benchmark> quarter_car = QuarterCar(/*road_holding=*/false);
  if (quarter_car.ok()) {
    std::vector<double> bo, miga;
    for (const auto& trace : RegretRows(*quarter_car, {20, 50, 100}, seeds, &rows, &tpe_version)) {
      bo.push_back(trace[99]);
    }
    // Against MIGA's 1,000 evaluations (Isight's 10 islands of 10 for 10 generations).
    for (int s = 1; s <= seeds; ++s) {
      coordinator::MigaOptions o;
      o.constraint_handling = coordinator::ConstraintHandling::kFeasibility;
      o.seed = s;
      auto a = coordinator::Miga::Create(quarter_car->problem, o);
      if (a.ok()) miga.push_back(Trace(**a, *quarter_car, 1000).back());
    }
    RecordTarget("quarter-car comfort, Bayesian-100 mean / MIGA-1000 mean",
                 "<= 1.01", Mean(bo) / Mean(miga), 1.01, /*higher_is_better=*/false, 4);
    std::cout << absl::StrFormat(
        "Quarter car: Bayesian-100 mean best %.6f m/s^2, MIGA-1000 mean best %.6f m/s^2.\n\n",
        Mean(bo), Mean(miga));
  } else {
    Progress(absl::StrCat("optimisers: no quarter car: ", quarter_car.status().message()));
  }
  PrintTable({"problem", "evaluations", "Bayesian", "TPE (Optuna " + tpe_version + ")", "MIGA",
              "random"},
             rows);

  // Two objectives: ZDT1 with 6 variables (optimum 120.667 at (11, 11)) and the quarter car's
  // comfort against road holding under its travel limit.
  const std::vector<int> hv_budgets =
      options.quick ? std::vector<int>{100} : std::vector<int>{100, 200};
  const sim::BenchmarkProblem* zdt1 = sim::FindBenchmarkProblem("zdt1");
  Benchmark z;
  z.name = "ZDT1, 6 variables";
  for (int i = 0; i < 6; ++i) {
    z.problem.variables.push_back(coordinator::Variable{absl::StrCat("x", i + 1), 0, 1, false, {}});
  }
  z.problem.num_objectives = 2;
  z.evaluate = [zdt1](const std::vector<CandidatePoint>& batch) {
    std::vector<PointResult> out(batch.size());
    for (size_t i = 0; i < batch.size(); ++i) {
      out[i].objectives.assign(2, 0.0);
      zdt1->evaluate(batch[i].x, out[i].objectives);
    }
    return out;
  };
  std::vector<std::vector<std::string>> hv_rows =
      HypervolumeRows(z, hv_budgets, seeds, std::vector<double>{11.0, 11.0});
  absl::StatusOr<Benchmark> two_objective = QuarterCar(/*road_holding=*/true);
  if (two_objective.ok()) {
    for (auto& row : HypervolumeRows(*two_objective, hv_budgets, seeds, std::nullopt)) {
      hv_rows.push_back(std::move(row));
    }
  } else {
    Progress(absl::StrCat("optimisers: no two-objective quarter car: ",
                          two_objective.status().message()));
  }
  std::cout << "\nTwo objectives, mean hypervolume of the feasible points evaluated (ZDT1's "
               "optimum 120.667; the quarter car's reference point is the worst of every "
               "run's non-dominated points plus 10 % of their range, in (m/s^2, N)):\n\n";
  PrintTable({"problem", "reference", "Bayesian evaluations", "Bayesian", "NSGA-II evaluations",
              "NSGA-II"},
             hv_rows);

  // The time of one Ask against the points told before it (Hartmann-6, seed 1).
  const TestProblem h = coordinator::bayesian_test::Hartmann6Problem();
  std::vector<std::pair<int, double>> asks;
  BayesianTrace({"Hartmann-6", h.problem, PointwiseEvaluator(h), -3.32237},
                options.quick ? 100 : 300, 1, &asks);
  std::vector<std::vector<std::string>> trows;
  for (const auto& [told, seconds] : asks) {
    if (told > 0 && (told == 13 || told % 50 == 0)) {
      trows.push_back({std::to_string(told), absl::StrFormat("%.1f", 1000.0 * seconds)});
    }
  }
  std::cout << "\nOne Ask on Hartmann-6 (default options, wall time):\n\n";
  PrintTable({"points told", "ms"}, trows);
  std::cout << "\n";
}

}  // namespace sprung::bench
