// sprung_bench_pagmo: optimiser quality against pagmo2 at equal evaluation budgets, in the
// same run, on the same functions (worker/sim/benchmarks, wrapped as a pagmo problem) and
// with the same hypervolume code (coordinator/algorithms/hypervolume.h) for both sides.
//
//   NSGA-II (Sprung, its defaults) against pagmo::nsga2 (its defaults) on ZDT1, ZDT2, ZDT3
//   (30 variables, reference (11, 11)) and DTLZ2 (3 objectives, 12 variables, reference
//   (2, 2, 2)): population 100, 100 generations counting the initial one = 10,000 evaluations.
//   MIGA (Sprung, Isight's defaults but for the budget) against a pagmo archipelago of
//   pagmo::sga islands on a ring: Rastrigin with 10 variables and the quarter-car study.
//
// Prints Markdown. Benchmark-only: built when CMake finds pagmo; the product never links it.
//   sprung_bench_pagmo [--quick]
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/algorithms/nsga2.h"
#include "pagmo/algorithm.hpp"
#include "pagmo/algorithms/nsga2.hpp"
#include "pagmo/algorithms/sga.hpp"
#include "pagmo/archipelago.hpp"
#include "pagmo/population.hpp"
#include "pagmo/problem.hpp"
#include "pagmo/topologies/ring.hpp"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::bench {
namespace {

using Objectives = std::function<std::vector<double>(const std::vector<double>&)>;

// What both optimisers see: bounds and a function returning the objectives (minimised).
struct Task {
  std::string name;
  std::vector<double> lower, upper;
  int num_objectives = 1;
  std::shared_ptr<const Objectives> evaluate;
};

// The task as a pagmo user-defined problem.
struct PagmoProblem {
  PagmoProblem() = default;
  explicit PagmoProblem(Task task) : task(std::move(task)) {}
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return (*task.evaluate)(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {task.lower, task.upper};
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(task.num_objectives);
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  Task task;
};

Task BenchmarkTask(const std::string& name) {
  const sim::BenchmarkProblem* p = sim::FindBenchmarkProblem(name);
  Task t;
  t.name = name;
  const int n = p->default_dimension;
  for (int i = 0; i < n; ++i) {
    const auto [lo, hi] = p->variable_bounds(i, n);
    t.lower.push_back(lo);
    t.upper.push_back(hi);
  }
  t.num_objectives = static_cast<int>(p->outputs.size());
  t.evaluate = std::make_shared<const Objectives>([p](const std::vector<double>& x) {
    std::vector<double> f(p->outputs.size());
    p->evaluate(x, f);
    return f;
  });
  return t;
}

// The quarter-car study: ks in [10, 60] kN/m and cs in [0.5, 6] kN s/m over 2 s of class C road
// at 20 m/s; minimise RMS body acceleration / (1 m/s^2) + RMS dynamic tyre force / (1 kN), the
// comfort against road-holding trade-off (soft damping helps one and hurts the other).
Task QuarterCarTask() {
  v1::EvaluateRequest request = RoadRequest("quarter_car", 2.0, 200.0, 0, "body_acc");
  v1::Metric* tyre = request.add_metrics();
  tyre->set_output("tyre_force");
  tyre->set_kind("rms");
  auto prepared = worker::PrepareRequest(request, {});
  std::shared_ptr<const sim::PreparedRequest> plan = *std::move(prepared);
  Task t;
  t.name = "quarter car";
  t.lower = {10000.0, 500.0};
  t.upper = {60000.0, 6000.0};
  t.evaluate = std::make_shared<const Objectives>([plan](const std::vector<double>& x) {
    sim::Candidate c;
    c.parameters = {{"ks", x[0]}, {"cs", x[1]}};
    const sim::CandidateResult r = plan->Evaluate(c);
    if (r.status != sim::EvaluationStatus::kOk) return std::vector<double>{1e9};
    return std::vector<double>{r.metrics.at("road/body_acc/rms") +
                               r.metrics.at("road/tyre_force/rms") / 1000.0};
  });
  return t;
}

coordinator::Problem ToProblem(const Task& t) {
  coordinator::Problem p;
  for (size_t i = 0; i < t.lower.size(); ++i) {
    p.variables.push_back({absl::StrCat("x", i + 1), t.lower[i], t.upper[i], false, {}});
  }
  p.num_objectives = t.num_objectives;
  return p;
}

// Runs an ask/tell algorithm to its end, counting the evaluations.
void Drive(coordinator::Algorithm& a, const Task& t, int64_t* evaluations) {
  while (!a.Done()) {
    std::vector<coordinator::PointResult> results;
    for (const coordinator::CandidatePoint& c : a.Ask()) {
      coordinator::PointResult r;
      r.id = c.id;
      r.objectives = (*t.evaluate)(c.x);
      results.push_back(std::move(r));
      ++*evaluations;
    }
    if (!a.Tell(results).ok()) return;
  }
}

// Hypervolume of the points that dominate the reference (the rest contribute nothing).
double Hv(const std::vector<std::vector<double>>& points, const std::vector<double>& ref) {
  std::vector<std::vector<double>> inside;
  for (const auto& p : points) {
    bool in = true;
    for (size_t j = 0; j < ref.size(); ++j) in = in && p[j] < ref[j];
    if (in) inside.push_back(p);
  }
  if (inside.empty()) return 0.0;
  return coordinator::Hypervolume(inside, ref).value_or(NAN);
}

std::string MeanSpread(const std::vector<double>& v, int decimals) {
  return absl::StrFormat("%.*f ± %.*f", decimals, Mean(v), decimals, StdDev(v));
}

void NsgaSection(int seeds) {
  constexpr int kPopulation = 100, kGenerations = 100;
  std::cout << absl::StrFormat(
      "### NSGA-II against pagmo2's nsga2, hypervolume at %d evaluations\n\n"
      "Population %d, %d generations counting the initial one (pagmo: `gen = %d`); each side "
      "at its own defaults (Sprung: docs/algorithms.md; pagmo: cr 0.95, eta_c 10, m 0.01, "
      "eta_m 50); seeds 1..%d; mean ± sample standard deviation; the hypervolume of each "
      "final population's points that dominate the reference, by the same code for both.\n\n",
      kPopulation * kGenerations, kPopulation, kGenerations, kGenerations - 1, seeds);
  struct Case {
    std::string name;
    std::vector<double> ref;
    double optimum;
  };
  const std::vector<Case> cases = {{"zdt1", {11, 11}, 120.0 + 2.0 / 3.0},
                                   {"zdt2", {11, 11}, 121.0 - 1.0 / 3.0},
                                   {"zdt3", {11, 11}, 128.78},
                                   {"dtlz2", {2, 2, 2}, 8.0 - std::acos(-1.0) / 6.0}};
  std::vector<std::vector<std::string>> rows;
  for (const Case& c : cases) {
    Progress("pagmo: nsga2 " + c.name);
    const Task task = BenchmarkTask(c.name);
    std::vector<double> ours, theirs;
    int64_t our_evals = 0, their_evals = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      coordinator::Nsga2Options options;
      options.population_size = kPopulation;
      options.generations = kGenerations;
      options.seed = static_cast<uint64_t>(seed);
      auto nsga2 = coordinator::Nsga2::Create(ToProblem(task), options);
      Drive(**nsga2, task, &our_evals);
      std::vector<std::vector<double>> front;
      for (const auto& m : (*nsga2)->Front()) front.push_back(m.objectives);
      ours.push_back(Hv(front, c.ref));

      pagmo::problem prob{PagmoProblem(task)};
      pagmo::population pop{prob, kPopulation, static_cast<unsigned>(seed)};
      pagmo::algorithm algo{pagmo::nsga2(kGenerations - 1, 0.95, 10.0, 0.01, 50.0,
                                         static_cast<unsigned>(seed))};
      pop = algo.evolve(pop);
      their_evals += static_cast<int64_t>(pop.get_problem().get_fevals());
      theirs.push_back(Hv(pop.get_f(), c.ref));
    }
    const double ratio = Mean(ours) / Mean(theirs);
    rows.push_back({c.name, Fixed(c.optimum, 3), MeanSpread(ours, 3), MeanSpread(theirs, 3),
                    Fixed(ratio, 4), absl::StrCat(our_evals / seeds, " / ", their_evals / seeds),
                    ratio >= 1.0 ? "met" : absl::StrFormat("**missed** by %.2f %%",
                                                           100.0 * (1.0 - ratio))});
  }
  PrintTable({"problem", "optimum", "Sprung NSGA-II", "pagmo nsga2", "Sprung / pagmo",
              "evaluations per run (Sprung / pagmo)", "target: at least pagmo's"},
             rows);
}

void MigaSection(int seeds, bool quick) {
  std::cout << "### MIGA against a pagmo archipelago of sga islands\n\n";
  struct Case {
    Task task;
    int islands, subpopulation, generations, pagmo_gen_per_evolve;
  };
  std::vector<Case> cases;
  // Rastrigin-10: 10 islands of 20 for 100 generations (20,000 evaluations); the quarter car
  // at Isight's defaults, 10 x 10 x 10 (1,000 evaluations of 2 s of road).
  cases.push_back({BenchmarkTask("rastrigin"), 10, 20, quick ? 25 : 100, 3});
  cases.push_back({QuarterCarTask(), 10, 10, 10, 3});
  std::vector<std::vector<std::string>> rows;
  for (const Case& c : cases) {
    Progress("pagmo: miga " + c.task.name);
    std::vector<double> ours, theirs;
    int64_t our_evals = 0, their_evals = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      coordinator::MigaOptions options;
      options.num_islands = c.islands;
      options.subpopulation_size = c.subpopulation;
      options.generations = c.generations;
      options.seed = static_cast<uint64_t>(seed);
      auto miga = coordinator::Miga::Create(ToProblem(c.task), options);
      if (!miga.ok()) {
        Progress(std::string(miga.status().message()));
        continue;
      }
      Drive(**miga, c.task, &our_evals);
      ours.push_back((*miga)->Front().at(0).objectives.at(0));

      // pagmo: the same islands and sub-populations; sga evolves `pagmo_gen_per_evolve`
      // generations between migrations, as many times as the budget allows.
      const int evolves = (c.generations - 1) / c.pagmo_gen_per_evolve;
      pagmo::problem prob{PagmoProblem(c.task)};
      pagmo::algorithm algo{pagmo::sga(static_cast<unsigned>(c.pagmo_gen_per_evolve), 0.9, 1.0,
                                       0.02, 1.0, 2, "exponential", "polynomial", "tournament",
                                       static_cast<unsigned>(seed))};
      pagmo::archipelago archi{pagmo::topology{pagmo::ring{}},
                               static_cast<pagmo::archipelago::size_type>(c.islands), algo, prob,
                               static_cast<pagmo::population::size_type>(c.subpopulation),
                               static_cast<unsigned>(seed)};
      archi.evolve(static_cast<unsigned>(evolves));
      archi.wait_check();
      double best = std::numeric_limits<double>::infinity();
      for (const auto& island : archi) {
        const pagmo::population pop = island.get_population();
        best = std::min(best, pop.champion_f()[0]);
        their_evals += static_cast<int64_t>(pop.get_problem().get_fevals());
      }
      theirs.push_back(best);
    }
    rows.push_back({c.task.name,
                    absl::StrFormat("%d x %d x %d", c.islands, c.subpopulation, c.generations),
                    MeanSpread(ours, 4), MeanSpread(theirs, 4),
                    absl::StrCat(our_evals / seeds, " / ", their_evals / seeds)});
  }
  PrintTable({"problem", "islands x size x generations", "Sprung MIGA best f",
              "pagmo archipelago (sga) best f", "evaluations per run (Sprung / pagmo)"},
             rows);
  std::cout << absl::StrFormat(
      "Lower is better; mean ± sample standard deviation over seeds 1..%d. Sprung's MIGA at "
      "Isight's defaults otherwise (docs/algorithms.md: binary genes of 20 bits, tournament, "
      "two-point crossover, mutation 0.01 per bit, migration of half an island every 5 "
      "generations); pagmo: sga at its defaults (exponential crossover 0.9, polynomial "
      "mutation 0.02, tournament of 2), a ring topology migrating between evolve calls every "
      "3 generations. Rastrigin's minimum is 0 at the origin; the quarter-car objective is "
      "RMS body acceleration (m/s^2) + RMS dynamic tyre force (kN).\n\n",
      seeds);
}

}  // namespace
}  // namespace sprung::bench

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int seeds = quick ? 2 : 5;
  sprung::bench::NsgaSection(seeds);
  sprung::bench::MigaSection(seeds, quick);
  return 0;
}
