#include "coordinator/algorithms/pareto.h"

#include <cmath>
#include <set>

#include "coordinator/algorithms/nsga2.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

Individual Ok(std::vector<double> f, double violation = 0.0) {
  Individual ind;
  ind.ok = true;
  ind.objectives = std::move(f);
  ind.total_violation = violation;
  return ind;
}

Individual Failed() { return Individual{}; }

TEST(ConstrainedDomination, FeasiblePointsDominateInfeasibleOnesWhateverTheirObjectives) {
  EXPECT_TRUE(ConstrainedDominates(Ok({10, 10}), Ok({0, 0}, 0.1)));
  EXPECT_FALSE(ConstrainedDominates(Ok({0, 0}, 0.1), Ok({10, 10})));
}

TEST(ConstrainedDomination, AmongInfeasiblePointsTheLowerViolationWins) {
  EXPECT_TRUE(ConstrainedDominates(Ok({5, 5}, 0.1), Ok({0, 0}, 0.2)));
  EXPECT_FALSE(ConstrainedDominates(Ok({0, 0}, 0.2), Ok({5, 5}, 0.1)));
  EXPECT_FALSE(ConstrainedDominates(Ok({0, 0}, 0.2), Ok({5, 5}, 0.2)));
}

TEST(ConstrainedDomination, FailedEvaluationsRankBehindEverything) {
  EXPECT_TRUE(ConstrainedDominates(Ok({1e9, 1e9}, 1e9), Failed()));
  EXPECT_FALSE(ConstrainedDominates(Failed(), Ok({1e9, 1e9}, 1e9)));
  EXPECT_FALSE(ConstrainedDominates(Failed(), Failed()));
}

TEST(ConstrainedDomination, FeasiblePointsComparePareto) {
  EXPECT_TRUE(ConstrainedDominates(Ok({1, 2}), Ok({1, 3})));
  EXPECT_FALSE(ConstrainedDominates(Ok({1, 3}), Ok({2, 1})));
  EXPECT_FALSE(ConstrainedDominates(Ok({1, 2}), Ok({1, 2})));
}

TEST(NonDominatedSort, PeelsFeasibleThenInfeasibleThenFailedFronts) {
  const std::vector<Individual> pop = {
      Failed(),   Ok({1, 4}),      Ok({2, 2}),      Ok({4, 1}),
      Ok({3, 3}), Ok({0, 0}, 1.0), Ok({0, 0}, 0.5), Ok({5, 5}),
  };
  const std::vector<std::vector<int>> fronts = NonDominatedSort(pop);
  ASSERT_EQ(fronts.size(), 6u);
  EXPECT_EQ(fronts[0], (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(fronts[1], (std::vector<int>{4}));
  EXPECT_EQ(fronts[2], (std::vector<int>{7}));
  EXPECT_EQ(fronts[3], (std::vector<int>{6}));
  EXPECT_EQ(fronts[4], (std::vector<int>{5}));
  EXPECT_EQ(fronts[5], (std::vector<int>{0}));
}

TEST(CrowdingDistance, GivesBoundariesInfinityAndInteriorsTheirNormalisedCuboid) {
  const std::vector<Individual> pop = {Ok({0, 4}), Ok({1, 2}), Ok({2, 1}), Ok({4, 0})};
  const std::vector<double> d = CrowdingDistance(pop, {0, 1, 2, 3});
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_TRUE(std::isinf(d[3]));
  EXPECT_DOUBLE_EQ(d[1], 2.0 / 4.0 + 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(d[2], 3.0 / 4.0 + 2.0 / 4.0);
}

// Half of every generation fails (and reports tempting objectives): none may reach the front.
TEST(Nsga2, FailedEvaluationsNeverEnterTheFront) {
  Problem p;
  p.variables = {Variable{"a", 0.0, 1.0, false, {}}, Variable{"b", 0.0, 1.0, false, {}}};
  p.num_objectives = 2;
  Nsga2Options options;
  options.population_size = 20;
  options.generations = 10;
  auto a = Nsga2::Create(p, options).value();
  std::set<int64_t> failed;
  while (!a->Done()) {
    std::vector<PointResult> results;
    for (const CandidatePoint& c : a->Ask()) {
      if (c.id % 2 == 0) {
        failed.insert(c.id);
        results.push_back(PointResult{c.id, false, {-1.0, -1.0}, {}});
      } else if (c.id % 7 == 0) {  // a diverged simulation that still says "ok"
        failed.insert(c.id);
        results.push_back(PointResult{c.id, true, {NAN, -1.0}, {}});
      } else {
        results.push_back(PointResult{c.id, true, {c.x[0], 1.0 - c.x[0] + c.x[1]}, {}});
      }
    }
    ASSERT_TRUE(a->Tell(results).ok());
    ASSERT_FALSE(a->Front().empty());
    for (const FrontMember& m : a->Front()) EXPECT_EQ(failed.count(m.id), 0u) << m.id;
  }
}

TEST(Nsga2, InfeasiblePointsNeverEnterTheFront) {
  Problem p;
  p.variables = {Variable{"a", 0.0, 1.0, false, {}}};
  p.num_objectives = 2;
  p.num_constraints = 1;
  Nsga2Options options;
  options.population_size = 20;
  options.generations = 10;
  auto a = Nsga2::Create(p, options).value();
  while (!a->Done()) {
    std::vector<PointResult> results;
    for (const CandidatePoint& c : a->Ask()) {
      // Feasible only for a >= 0.5: the unconstrained front would span [0, 1].
      results.push_back(
          PointResult{c.id, true, {c.x[0], 1.0 - c.x[0]}, {std::max(0.0, 0.5 - c.x[0])}});
    }
    ASSERT_TRUE(a->Tell(results).ok());
    for (const FrontMember& m : a->Front()) EXPECT_GE(m.x[0], 0.5);
  }
  EXPECT_FALSE(a->Front().empty());
}

}  // namespace
}  // namespace sprung::coordinator
