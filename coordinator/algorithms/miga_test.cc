#include "coordinator/algorithms/miga.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coordinator/algorithms/test_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using test_util::MakeBenchmark;
using test_util::RunStudy;

std::unique_ptr<Miga> MakeMiga(const Problem& problem, const MigaOptions& options) {
  absl::StatusOr<std::unique_ptr<Miga>> a = Miga::Create(problem, options);
  EXPECT_TRUE(a.ok()) << a.status();
  return a.ok() ? std::move(a).value() : nullptr;
}

double BestObjective(const Algorithm& a) {
  const std::vector<FrontMember> front = a.Front();
  EXPECT_EQ(front.size(), 1u);
  return front.empty() ? INFINITY : front[0].objectives[0];
}

// Isight's defaults with 1,000 generations: 10 islands x 10 x 1,000 = 100,000 evaluations.
// Every local minimum of Rastrigin off the origin scores >= 0.99 (one coordinate one basin
// away), so < 0.01 means the global basin was found and descended to the 20-bit grid. At
// 10,000 evaluations these seeds still sit 3 to 7 basins away; at 30,000, 0 to 4 (see
// docs/algorithms.md).
TEST(Miga, FindsTheRastrigin10GlobalBasinWithIsightDefaultsIn100kEvaluations) {
  const test_util::Benchmark b = MakeBenchmark("rastrigin", 10);
  for (int seed = 1; seed <= 3; ++seed) {
    MigaOptions options;
    options.generations = 1000;
    options.seed = seed;
    std::unique_ptr<Miga> a = MakeMiga(b.problem, options);
    RunStudy(*a, b);
    const double best = BestObjective(*a);
    std::printf("rastrigin-10 seed %d: best %.6f\n", seed, best);
    EXPECT_LT(best, 0.01);
  }
}

// Rosenbrock's curved valley; the minimum is 0 at (1, 1). 10,000 evaluations; these seeds
// measure 0.0001 to 0.28 at 10,000 and <= 0.005 at 100,000 evaluations.
TEST(Miga, DescendsRosenbrocksValleyToItsMinimum) {
  const test_util::Benchmark b = MakeBenchmark("rosenbrock", 2);
  for (int seed = 1; seed <= 3; ++seed) {
    MigaOptions options;
    options.generations = 1000;
    options.seed = seed;
    std::unique_ptr<Miga> a = MakeMiga(b.problem, options);
    RunStudy(*a, b);
    const double best = BestObjective(*a);
    std::printf("rosenbrock-2 seed %d: best %.6f\n", seed, best);
    EXPECT_LT(best, 0.01);
    EXPECT_NEAR(a->Front()[0].x[0], 1.0, 0.1);
  }
}

// minimise x0 + x1 on [0, 1]^2 subject to x0 + x1 >= 1: the optimum, 1, lies on the
// constraint, so an algorithm that ignores the constraint ends at 0.
Problem LineConstrainedProblem() {
  Problem p;
  p.variables = {Variable{"a", 0.0, 1.0, false, {}}, Variable{"b", 0.0, 1.0, false, {}}};
  p.num_constraints = 1;
  return p;
}

std::vector<PointResult> EvaluateLine(const std::vector<CandidatePoint>& batch) {
  std::vector<PointResult> out;
  for (const CandidatePoint& c : batch) {
    const double sum = c.x[0] + c.x[1];
    out.push_back(PointResult{c.id, true, {sum}, {std::max(0.0, 1.0 - sum)}});
  }
  return out;
}

void ExpectFeasibleOptimum(MigaOptions options) {
  options.generations = 40;
  std::unique_ptr<Miga> a = MakeMiga(LineConstrainedProblem(), options);
  while (!a->Done()) ASSERT_TRUE(a->Tell(EvaluateLine(a->Ask())).ok());
  const std::vector<FrontMember> front = a->Front();
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(front[0].violations[0], 0.0);
  EXPECT_GE(front[0].objectives[0], 1.0);
  EXPECT_LT(front[0].objectives[0], 1.01);
}

// With exponent 2 an exterior penalty's optimum sits just outside the constraint (here at
// violation 1 / (2 * multiplier)); a positive base makes any violation cost at least the base.
TEST(Miga, PenaltyWithABaseKeepsTheBestPointFeasible) {
  MigaOptions options;
  options.constraint_handling = ConstraintHandling::kPenalty;
  options.penalty_base = 1.0;
  ExpectFeasibleOptimum(options);
}

TEST(Miga, DefaultPenaltyLeavesAtMostTheExteriorPenaltysViolation) {
  MigaOptions options;  // base 0, multiplier 1000, exponent 2
  options.generations = 40;
  std::unique_ptr<Miga> a = MakeMiga(LineConstrainedProblem(), options);
  while (!a->Done()) ASSERT_TRUE(a->Tell(EvaluateLine(a->Ask())).ok());
  const FrontMember best = a->Front().at(0);
  EXPECT_LE(best.violations[0], 2.0 / (2.0 * options.penalty_multiplier));
  EXPECT_GT(best.objectives[0], 0.99);
}

TEST(Miga, FeasibilityRulesKeepTheBestPointFeasible) {
  MigaOptions options;
  options.constraint_handling = ConstraintHandling::kFeasibility;
  ExpectFeasibleOptimum(options);
}

TEST(Miga, FailedEvaluationsNeverBecomeTheBest) {
  Problem p;
  p.variables = {Variable{"a", -1.0, 1.0, false, {}}};
  MigaOptions options;
  options.generations = 5;
  std::unique_ptr<Miga> a = MakeMiga(p, options);
  while (!a->Done()) {
    std::vector<PointResult> results;
    for (const CandidatePoint& c : a->Ask()) {
      // Negative a "diverges" (reports a hugely negative objective that must be ignored).
      results.push_back(c.x[0] < 0.0 ? PointResult{c.id, false, {-1e9}, {}}
                                     : PointResult{c.id, true, {c.x[0]}, {}});
    }
    ASSERT_TRUE(a->Tell(results).ok());
  }
  ASSERT_EQ(a->Front().size(), 1u);
  EXPECT_GE(a->Front()[0].x[0], 0.0);
  EXPECT_TRUE(std::isinf(a->Fitness(Individual{})));
}

TEST(Miga, IntegerAndLevelVariablesStayOnTheirValues) {
  Problem p;
  p.variables = {Variable{"n", 0.0, 10.0, true, {}},
                 Variable{"level", 0.5, 4.0, false, {0.5, 1.25, 4.0}},
                 Variable{"c", -1.0, 1.0, false, {}}};
  MigaOptions options;
  options.generations = 20;
  std::unique_ptr<Miga> a = MakeMiga(p, options);
  while (!a->Done()) {
    std::vector<PointResult> results;
    for (const CandidatePoint& c : a->Ask()) {
      EXPECT_EQ(c.x[0], std::round(c.x[0]));
      EXPECT_TRUE(c.x[1] == 0.5 || c.x[1] == 1.25 || c.x[1] == 4.0) << c.x[1];
      const double f =
          (c.x[0] - 3.3) * (c.x[0] - 3.3) + (c.x[1] - 1.3) * (c.x[1] - 1.3) + c.x[2] * c.x[2];
      results.push_back(PointResult{c.id, true, {f}, {}});
    }
    ASSERT_TRUE(a->Tell(results).ok());
  }
  const FrontMember best = a->Front().at(0);
  EXPECT_EQ(best.x[0], 3.0);
  EXPECT_EQ(best.x[1], 1.25);
}

TEST(Miga, ObjectiveWeightsFormTheScalarFitness) {
  Problem p;
  p.variables = {Variable{"a", 0.0, 1.0, false, {}}};
  p.num_objectives = 2;
  MigaOptions options;
  options.objective_weights = {2.0, -0.5};
  std::unique_ptr<Miga> a = MakeMiga(p, options);
  Individual ind;
  ind.ok = true;
  ind.objectives = {3.0, 4.0};
  EXPECT_EQ(a->Fitness(ind), 4.0);
}

// Ring migration every `migration_interval` generations. Before the first interval every
// island holds only its own offspring and the best point lives on one island; right after
// each interval there are immigrants, and the best point (which its island sent on) lives on
// its island and the next one too.
TEST(Miga, MigratesAlongTheRingEveryInterval) {
  const test_util::Benchmark b = MakeBenchmark("rastrigin", 4);
  MigaOptions options;
  options.num_islands = 3;
  options.subpopulation_size = 6;
  options.migration_interval = 3;
  options.generations = 9;
  std::unique_ptr<Miga> a = MakeMiga(b.problem, options);
  for (int g = 1; g <= 9; ++g) {
    RunStudy(*a, b, 1);
    const int64_t best = a->Front().at(0).id;
    int foreign = 0;
    std::vector<bool> holds_best(3, false);
    for (int i = 0; i < 3; ++i) {
      for (const Individual& ind : a->Population(i)) {
        foreign += ind.island != i;
        if (ind.id == best) holds_best[i] = true;
      }
    }
    const int holders = static_cast<int>(std::count(holds_best.begin(), holds_best.end(), true));
    if (g < 3) {
      EXPECT_EQ(foreign, 0) << "generation " << g;
      EXPECT_EQ(holders, 1) << "generation " << g;
    }
    if (g % 3 == 0) {
      EXPECT_GT(foreign, 0) << "generation " << g;
      bool next_holds_too = false;
      for (int i = 0; i < 3; ++i) next_holds_too |= holds_best[i] && holds_best[(i + 1) % 3];
      EXPECT_TRUE(next_holds_too) << "generation " << g;
    }
  }
}

TEST(MigaOptionsValidate, NamesTheOffendingField) {
  struct Case {
    void (*mutate)(MigaOptions&);
    const char* field;
  };
  const Case cases[] = {
      {[](MigaOptions& o) { o.num_islands = 0; }, "num_islands"},
      {[](MigaOptions& o) { o.subpopulation_size = 1; }, "subpopulation_size"},
      {[](MigaOptions& o) { o.generations = 0; }, "generations"},
      {[](MigaOptions& o) { o.crossover_rate = 2; }, "crossover_rate"},
      {[](MigaOptions& o) { o.mutation_rate = -1; }, "mutation_rate"},
      {[](MigaOptions& o) { o.migration_rate = 1.5; }, "migration_rate"},
      {[](MigaOptions& o) { o.migration_interval = 0; }, "migration_interval"},
      {[](MigaOptions& o) { o.elite_size = 11; }, "elite_size"},
      {[](MigaOptions& o) { o.relative_tournament_size = 0; }, "relative_tournament_size"},
      {[](MigaOptions& o) { o.gene_size = 60; }, "gene_size"},
      {[](MigaOptions& o) { o.penalty_base = -1; }, "penalty_base"},
      {[](MigaOptions& o) { o.penalty_multiplier = INFINITY; }, "penalty_multiplier"},
      {[](MigaOptions& o) { o.penalty_exponent = 0; }, "penalty_exponent"},
  };
  EXPECT_TRUE(MigaOptions{}.Validate().ok());
  for (const Case& c : cases) {
    MigaOptions o;
    c.mutate(o);
    const absl::Status s = o.Validate();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.field;
    EXPECT_NE(s.message().find(c.field), std::string::npos) << s.message();
  }
  Problem p = LineConstrainedProblem();
  MigaOptions o;
  o.constraint_scales = {0.0};
  EXPECT_NE(o.ValidateFor(p).message().find("constraint_scales[0]"), std::string::npos)
      << o.ValidateFor(p);
  o = MigaOptions{};
  o.objective_weights = {1.0, 2.0};
  EXPECT_NE(o.ValidateFor(p).message().find("objective_weights"), std::string::npos);
}

}  // namespace
}  // namespace sprung::coordinator
