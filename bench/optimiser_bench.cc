// Section "Optimisers at small budgets": Bayesian optimisation against Optuna's TPE
// (bench/optuna_tpe.py, Debian's python3-optuna), MIGA and random search at equal budgets on
// Branin, Hartmann-6 and the quarter-car comfort study (examples/quarter-car-bayesian.yaml,
// simulated in this process); hypervolume on ZDT1 against NSGA-II at ten times the budget; and
// the time one Ask takes as the points grow. Every run is seeded (seeds 1..10), and each
// figure is the mean over the seeds of the best value found within the budget.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "cli/client/proto_file.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/bayesian/bayesian.h"
#include "coordinator/algorithms/bayesian/test_problems.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/algorithms/nsga2.h"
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

// Optuna's TPE traces, one per seed; empty when Optuna is not installed.
std::vector<std::vector<double>> TpeTraces(const std::string& function, int budget, int seeds,
                                           std::string* version) {
  std::string command = absl::StrCat("/usr/bin/python3 ", SPRUNG_BENCH_SOURCE_DIR,
                                     "/optuna_tpe.py ", function, " ", budget);
  for (int s = 1; s <= seeds; ++s) absl::StrAppend(&command, " ", s);
  absl::StatusOr<nlohmann::json> out = RunJsonCommand(command);
  if (!out.ok()) {
    Progress(absl::StrCat("optimisers: no TPE figures: ", out.status().message()));
    return {};
  }
  *version = (*out)["optuna"].get<std::string>();
  return (*out)["traces"].get<std::vector<std::vector<double>>>();
}

// The quarter-car study of examples/quarter-car-bayesian.yaml, simulated on two threads.
absl::StatusOr<Benchmark> QuarterCar() {
  v1::StudySpec spec;
  SPRUNG_RETURN_IF_ERROR(cli::ReadMessageFile(
      absl::StrCat(SPRUNG_BENCH_SOURCE_DIR, "/../examples/quarter-car-bayesian.yaml"), &spec));
  SPRUNG_ASSIGN_OR_RETURN(std::shared_ptr<coordinator::StudyPlan> plan,
                          coordinator::BuildStudyPlan(spec, "bench"));
  auto evaluator = std::make_shared<coordinator::InProcessEvaluator>(2);
  Benchmark b;
  b.name = "quarter-car comfort (m/s^2)";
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
std::vector<std::vector<double>> RegretRows(const Benchmark& b, const std::vector<int>& budgets, int seeds,
                const std::string& tpe_function, std::vector<std::vector<std::string>>* rows,
                std::string* tpe_version) {
  const int budget = budgets.back();
  std::vector<std::vector<double>> bo, miga, random;
  for (int s = 1; s <= seeds; ++s) {
    Progress(absl::StrCat("optimisers: ", b.name, " seed ", s));
    bo.push_back(BayesianTrace(b, budget, s));
    miga.push_back(MigaTrace(b, budget, s));
    random.push_back(RandomTrace(b, budget, s));
  }
  const std::vector<std::vector<double>> tpe =
      tpe_function.empty() ? std::vector<std::vector<double>>{}
                           : TpeTraces(tpe_function, budget, seeds, tpe_version);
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
    RegretRows({"Branin", p.problem, PointwiseEvaluator(p), 0.397887}, budgets, seeds, "branin",
               &rows, &tpe_version);
  }
  {
    const TestProblem p = coordinator::bayesian_test::Hartmann6Problem();
    RegretRows({"Hartmann-6", p.problem, PointwiseEvaluator(p), -3.32237}, budgets, seeds,
               "hartmann6", &rows, &tpe_version);
  }
  absl::StatusOr<Benchmark> quarter_car = QuarterCar();
  if (quarter_car.ok()) {
    std::vector<double> bo, miga;
    for (const auto& trace : RegretRows(*quarter_car, {20, 50, 100}, seeds, "", &rows,
                                        &tpe_version)) {
      bo.push_back(trace.back());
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

  // ZDT1, 6 variables: hypervolume at (11, 11), optimum 120.667.
  const sim::BenchmarkProblem* zdt1 = sim::FindBenchmarkProblem("zdt1");
  Benchmark z;
  z.name = "ZDT1";
  for (int i = 0; i < 6; ++i) {
    z.problem.variables.push_back(coordinator::Variable{absl::StrCat("x", i + 1), 0, 1, false, {}});
  }
  z.problem.num_objectives = 2;
  std::vector<std::vector<std::string>> zrows;
  for (int budget : options.quick ? std::vector<int>{100} : std::vector<int>{100, 200}) {
    std::vector<double> bo_hv, nsga_hv;
    for (int s = 1; s <= seeds; ++s) {
      Progress(absl::StrCat("optimisers: ZDT1 budget ", budget, " seed ", s));
      auto front_hv = [&](Algorithm& a) -> double {
        while (!a.Done()) {
          const std::vector<CandidatePoint> batch = a.Ask();
          std::vector<PointResult> results;
          for (const CandidatePoint& c : batch) {
            PointResult r;
            r.id = c.id;
            r.objectives.assign(2, 0.0);
            zdt1->evaluate(c.x, r.objectives);
            results.push_back(r);
          }
          if (!a.Tell(results).ok()) return NAN;
        }
        std::vector<std::vector<double>> points;
        for (const auto& m : a.Front()) points.push_back(m.objectives);
        auto hv = coordinator::Hypervolume(points, {11, 11});
        return hv.ok() ? *hv : NAN;
      };
      coordinator::BayesianOptions bo;
      bo.max_evaluations = budget;
      bo.seed = s;
      auto b = coordinator::BayesianOptimizer::Create(z.problem, bo);
      if (b.ok()) bo_hv.push_back(front_hv(**b));
      coordinator::Nsga2Options no;
      no.population_size = budget / 5;
      no.generations = 50;
      no.seed = s;
      auto n = coordinator::Nsga2::Create(z.problem, no);
      if (n.ok()) nsga_hv.push_back(front_hv(**n));
    }
    zrows.push_back({std::to_string(budget), absl::StrFormat("%.3f", Mean(bo_hv)),
                     std::to_string(budget * 10), absl::StrFormat("%.3f", Mean(nsga_hv))});
  }
  std::cout << "\nZDT1 with 6 variables, mean hypervolume at (11, 11) (optimum 120.667):\n\n";
  PrintTable({"Bayesian evaluations", "Bayesian", "NSGA-II evaluations", "NSGA-II"}, zrows);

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
