// End-to-end optimisation results of BayesianOptimizer against the known optima of standard test
// problems, each with a bound that a working Bayesian optimiser meets at the budget and random
// search of the same budget does not (checked here too, over several seeds, so the bound is
// known to discriminate).
#include <cmath>
#include <cstdio>
#include <limits>

#include "coordinator/algorithms/bayesian/bayesian.h"
#include "coordinator/algorithms/bayesian/test_problems.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/algorithms/test_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using bayesian_test::BraninProblem;
using bayesian_test::EvaluateCandidate;
using bayesian_test::GramacyProblem;
using bayesian_test::Hartmann6Problem;
using bayesian_test::RandomSearchBest;
using bayesian_test::TestProblem;

// Smaller multi-start and search than the defaults, to keep the suite fast.
BayesianOptions TestOptions(int evaluations, uint64_t seed) {
  BayesianOptions o;
  o.max_evaluations = evaluations;
  o.seed = seed;
  o.hyper_starts = 2;
  o.num_candidates = 1000;
  o.refine_starts = 2;
  o.refine_max_evaluations = 60;
  return o;
}

double BestFound(const TestProblem& p, const BayesianOptions& options) {
  auto bo = BayesianOptimizer::Create(p.problem, options);
  EXPECT_TRUE(bo.ok()) << bo.status();
  bayesian_test::RunToDone(**bo, p);
  const std::vector<FrontMember> front = (*bo)->Front();
  return front.empty() ? std::numeric_limits<double>::infinity() : front.front().objectives[0];
}

// Hypervolume (reference (11, 11), as the NSGA-II tests use) of the feasible non-dominated
// points among `evaluations` uniformly random points of ZDT1 with 6 variables.
double RandomSearchZdt1Hypervolume(int evaluations, uint64_t seed) {
  const test_util::Benchmark b = test_util::MakeBenchmark("zdt1", 6);
  Random rng(seed);
  std::vector<std::vector<double>> points;
  for (int k = 0; k < evaluations; ++k) {
    CandidatePoint c{k, 0, 0, RandomPoint(b.problem.variables, rng)};
    points.push_back(test_util::Evaluate(b, c).objectives);
  }
  return Hypervolume2D(points, {11.0, 11.0});
}

double BayesianZdt1Hypervolume(const BayesianOptions& options) {
  const test_util::Benchmark b = test_util::MakeBenchmark("zdt1", 6);
  auto bo = BayesianOptimizer::Create(b.problem, options);
  EXPECT_TRUE(bo.ok()) << bo.status();
  test_util::RunStudy(**bo, b);
  return test_util::FrontHypervolume(**bo, {11.0, 11.0});
}

// Random search's best over seeds 1..10 at `budget` evaluations, the yardstick every bound below
// must beat.
double BestRandomSearchOfTenSeeds(const TestProblem& p, int budget) {
  double best = std::numeric_limits<double>::infinity();
  for (uint64_t s = 1; s <= 10; ++s) best = std::min(best, RandomSearchBest(p, budget, s));
  return best;
}

// Surveyed (seeds 1-10, these options): BO reaches 0.397890-0.398148 (optimum 0.397887);
// random search's best of 60 is 0.44-2.33, so 0.41 separates them where 0.5 would not.
TEST(BayesianOptimisation, BraninWithinSixtyEvaluationsBelow0Point41WhereRandomSearchIsNot) {
  const TestProblem p = BraninProblem();
  EXPECT_GT(BestRandomSearchOfTenSeeds(p, 60), 0.41);
  for (uint64_t seed : {1, 2, 3}) {
    const double best = BestFound(p, TestOptions(60, seed));
    std::printf("branin seed %d: %.6f\n", static_cast<int>(seed), best);
    EXPECT_LT(best, 0.41) << "seed " << seed;
  }
}

// Surveyed (seeds 1-10): BO reaches -3.32235 (global) on 6 seeds, -3.20 (the second basin) or
// -3.13 on the rest, with batch_size 1 or 4; random search's best of 120 is -2.73.
TEST(BayesianOptimisation, Hartmann6WithinOneHundredTwentyEvaluationsBelowMinus3) {
  const TestProblem p = Hartmann6Problem();
  EXPECT_GT(BestRandomSearchOfTenSeeds(p, 120), -3.0);
  for (const auto& [seed, batch] : {std::pair<uint64_t, int>{1, 1}, {2, 4}}) {
    BayesianOptions o = TestOptions(120, seed);
    o.batch_size = batch;
    const double best = BestFound(p, o);
    std::printf("hartmann6 seed %d batch %d: %.6f\n", static_cast<int>(seed), batch, best);
    EXPECT_LT(best, -3.0) << "seed " << seed << " batch " << batch;
  }
}

// Gramacy's toy: the unconstrained optimum (0, 0) is infeasible. Surveyed (seeds 1-10): BO's
// best feasible value after 40 evaluations is 0.5999-0.6052 (optimum 0.5998); random search's
// is 0.6995-0.938.
TEST(BayesianOptimisation, ConstrainedToyReturnsAFeasiblePointNearTheConstrainedOptimum) {
  const TestProblem p = GramacyProblem();
  EXPECT_GT(BestRandomSearchOfTenSeeds(p, 40), 0.65);
  for (uint64_t seed : {1, 2, 3}) {
    auto bo = BayesianOptimizer::Create(p.problem, TestOptions(40, seed));
    ASSERT_TRUE(bo.ok());
    bayesian_test::RunToDone(**bo, p);
    const std::vector<FrontMember> front = (*bo)->Front();
    ASSERT_EQ(front.size(), 1u) << "seed " << seed;
    EXPECT_EQ(front[0].violations, (std::vector<double>{0.0, 0.0}));
    std::printf("gramacy seed %d: %.6f at (%.4f, %.4f)\n", static_cast<int>(seed),
                front[0].objectives[0], front[0].x[0], front[0].x[1]);
    EXPECT_LT(front[0].objectives[0], 0.65) << "seed " << seed;
  }
}

// ZDT1 with 6 variables; hypervolume with reference (11, 11), optimum 120.667. Surveyed (seeds
// 1-10): BO's front after 100 evaluations reaches 120.626-120.653;
// random search's 100 points reach 97.0-112.6.
TEST(BayesianOptimisation, Zdt1HypervolumeAfterOneHundredEvaluationsAbove120) {
  double random = 0.0;
  for (uint64_t s = 1; s <= 10; ++s) random = std::max(random, RandomSearchZdt1Hypervolume(100, s));
  EXPECT_LT(random, 120.0);
  for (uint64_t seed : {1, 2}) {
    const double hv = BayesianZdt1Hypervolume(TestOptions(100, seed));
    std::printf("zdt1 seed %d: hypervolume %.4f\n", static_cast<int>(seed), hv);
    EXPECT_GT(hv, 120.0) << "seed " << seed;
  }
}

// Coverage of the forecasts' 95 % intervals, over the model-chosen points of 10 seeds.
struct Calibration {
  int forecasts = 0;
  int within_95 = 0;
};

Calibration ForecastCoverage(const TestProblem& p, int evaluations) {
  Calibration c;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    auto bo = BayesianOptimizer::Create(p.problem, TestOptions(evaluations, seed));
    EXPECT_TRUE(bo.ok()) << bo.status();
    while (!(*bo)->Done()) {
      std::vector<PointResult> results;
      for (const CandidatePoint& point : (*bo)->Ask()) {
        results.push_back(EvaluateCandidate(p, point));
        if (!point.prediction.has_value()) continue;
        ++c.forecasts;
        const double error = results.back().objectives[0] - point.prediction->mean[0];
        if (std::abs(error) <= 1.96 * point.prediction->sd[0]) ++c.within_95;
      }
      EXPECT_TRUE((*bo)->Tell(results).ok());
    }
  }
  std::printf("%d forecasts, %d within their 95 %% interval\n", c.forecasts, c.within_95);
  return c;
}

// The forecasts the dashboard shows are honest about their error on a smooth function: over
// 10 seeds of Branin at 60 evaluations, 96.4 % of the results fell within the 95 % interval
// (Hartmann-6, rougher at this budget, 74 %: docs/algorithms.md).
TEST(BayesianForecasts, BraninResultsFallWithinThe95PercentIntervalAsOftenAsClaimed) {
  const Calibration c = ForecastCoverage(BraninProblem(), 60);
  ASSERT_EQ(c.forecasts, 550);  // 10 seeds x (60 - 5 design points)
  EXPECT_GE(c.within_95, 0.9 * c.forecasts);
}

}  // namespace
}  // namespace sprung::coordinator
