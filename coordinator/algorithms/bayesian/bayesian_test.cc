// The ask/tell contract of BayesianOptimizer: option validation, the initial design, told-order
// independence, bit-identical checkpoint continuation, failures, warm starts, batches, discrete
// variables and the cost cap. Optimisation quality is in optimisation_test.cc.
#include "coordinator/algorithms/bayesian/bayesian.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "coordinator/algorithms/bayesian/gaussian_process.h"
#include "coordinator/algorithms/bayesian/latin_hypercube.h"
#include "coordinator/algorithms/bayesian/test_problems.h"
#include "coordinator/algorithms/bayesian/unit_box.h"
#include "coordinator/algorithms/pareto.h"
#include "coordinator/algorithms/test_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using bayesian_test::BraninProblem;
using bayesian_test::EvaluateCandidate;
using bayesian_test::RunToDone;
using bayesian_test::TestProblem;
using ::testing::HasSubstr;

// Small and fast: these tests check the contract, not the optimisation.
BayesianOptions FastOptions(int evaluations, uint64_t seed = 1) {
  BayesianOptions o;
  o.max_evaluations = evaluations;
  o.seed = seed;
  o.hyper_starts = 1;
  o.hyper_max_evaluations = 50;
  o.num_candidates = 200;
  o.refine_starts = 1;
  o.refine_max_evaluations = 30;
  return o;
}

std::unique_ptr<BayesianOptimizer> Make(const Problem& problem, const BayesianOptions& options) {
  absl::StatusOr<std::unique_ptr<BayesianOptimizer>> bo =
      BayesianOptimizer::Create(problem, options);
  EXPECT_TRUE(bo.ok()) << bo.status();
  return bo.ok() ? std::move(*bo) : nullptr;
}

std::vector<PointResult> EvaluateBatch(const TestProblem& p,
                                       const std::vector<CandidatePoint>& batch) {
  std::vector<PointResult> results;
  for (const CandidatePoint& c : batch) results.push_back(EvaluateCandidate(p, c));
  return results;
}

void ExpectSameCandidates(const std::vector<CandidatePoint>& a,
                          const std::vector<CandidatePoint>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].generation, b[i].generation);
    EXPECT_EQ(a[i].x, b[i].x) << "candidate " << a[i].id;  // bit for bit
    ASSERT_EQ(a[i].prediction.has_value(), b[i].prediction.has_value()) << a[i].id;
    if (a[i].prediction.has_value()) {
      EXPECT_EQ(a[i].prediction->mean, b[i].prediction->mean) << "candidate " << a[i].id;
      EXPECT_EQ(a[i].prediction->sd, b[i].prediction->sd) << "candidate " << a[i].id;
    }
  }
}

TEST(BayesianOptions, ValidateNamesTheBadField) {
  const std::vector<std::pair<std::string, std::function<void(BayesianOptions&)>>> cases{
      {"max_evaluations", [](BayesianOptions& o) { o.max_evaluations = 0; }},
      {"batch_size", [](BayesianOptions& o) { o.batch_size = 0; }},
      {"initial_points", [](BayesianOptions& o) { o.initial_points = 0; }},
      {"max_gp_points", [](BayesianOptions& o) { o.max_gp_points = 9; }},
      {"refit_interval", [](BayesianOptions& o) { o.refit_interval = 0; }},
      {"hyper_starts", [](BayesianOptions& o) { o.hyper_starts = -1; }},
      {"hyper_max_evaluations", [](BayesianOptions& o) { o.hyper_max_evaluations = 0; }},
      {"num_candidates", [](BayesianOptions& o) { o.num_candidates = 0; }},
      {"refine_starts", [](BayesianOptions& o) { o.refine_starts = -1; }},
      {"refine_max_evaluations", [](BayesianOptions& o) { o.refine_max_evaluations = 0; }},
      {"mc_samples", [](BayesianOptions& o) { o.mc_samples = 0; }}};
  EXPECT_TRUE(BayesianOptions().Validate().ok());
  for (const auto& [field, spoil] : cases) {
    BayesianOptions o;
    spoil(o);
    const absl::Status s = o.Validate();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << field;
    EXPECT_THAT(std::string(s.message()), HasSubstr("BayesianOptions." + field + ":")) << field;
    EXPECT_FALSE(BayesianOptimizer::Create(BraninProblem().problem, o).ok()) << field;
  }
}

TEST(BayesianOptimizer, CreateRefusesMoreThanThreeObjectives) {
  Problem p = BraninProblem().problem;
  p.num_objectives = 4;
  const absl::Status s = BayesianOptimizer::Create(p, BayesianOptions()).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("Problem.num_objectives"));
}

TEST(BayesianOptimizer, FirstAskIsALatinHypercubeOfTwoDPlusOnePoints) {
  const TestProblem p = BraninProblem();
  auto bo = Make(p.problem, FastOptions(20));
  const std::vector<CandidatePoint> design = bo->Ask();
  ASSERT_EQ(design.size(), 5u);  // 2 d + 1 for d = 2
  for (size_t i = 0; i < p.problem.variables.size(); ++i) {
    const Variable& v = p.problem.variables[i];
    std::set<int> strata;
    for (const CandidatePoint& c : design) {
      strata.insert(static_cast<int>(5.0 * (c.x[i] - v.lower) / (v.upper - v.lower)));
    }
    EXPECT_EQ(strata.size(), 5u) << "every fifth of " << v.name << " holds one point";
  }
  ExpectSameCandidates(bo->Ask(), design);  // asked again before Tell: the same batch
  ASSERT_TRUE(bo->Tell(EvaluateBatch(p, design)).ok());
  EXPECT_EQ(bo->Generation(), 1);
  EXPECT_EQ(bo->Ask().size(), 1u);  // then batch_size points
}

// Enqueued designs open the first Ask as given; the Latin hypercube fills the rest of the
// 2 d + 1 initial points, and more enqueued designs than that are all evaluated first.
TEST(BayesianOptimizer, EnqueuedDesignsOpenTheFirstAskAndTheHypercubeFillsTheRest) {
  const TestProblem p = BraninProblem();
  BayesianOptions options = FastOptions(20);
  options.enqueue = {{1.0, 2.0}, {-5.0, 15.0}};
  auto bo = Make(p.problem, options);
  const std::vector<CandidatePoint> first = bo->Ask();
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[0].x, options.enqueue[0]);
  EXPECT_EQ(first[1].x, options.enqueue[1]);
  EXPECT_EQ(first[0].id, 0);
  EXPECT_EQ(first[4].id, 4);
  options.enqueue.assign(7, {2.5, 7.5});
  EXPECT_EQ(Make(p.problem, options)->Ask().size(), 7u);
  options.max_evaluations = 3;
  EXPECT_EQ(Make(p.problem, options)->Ask().size(), 3u);  // trimmed to the budget
}

TEST(BayesianOptimizer, CreateRefusesEnqueuedDesignsThatDoNotFitTheProblem) {
  const Problem p = BraninProblem().problem;  // x1 in [-5, 10], x2 in [0, 15]
  BayesianOptions options;
  options.enqueue = {{1.0, 2.0}, {1.0}};
  auto short_one = BayesianOptimizer::Create(p, options);
  EXPECT_THAT(std::string(short_one.status().message()),
              HasSubstr("BayesianOptions.enqueue[1]: has 1 values, the problem has 2 variables"));
  options.enqueue = {{11.0, 2.0}};
  auto outside = BayesianOptimizer::Create(p, options);
  EXPECT_THAT(std::string(outside.status().message()),
              HasSubstr("BayesianOptions.enqueue[0]: x1 = 11 is outside [-5, 10]"));
}

TEST(BayesianOptimizer, TellRefusesUnknownAndMissingIds) {
  const TestProblem p = BraninProblem();
  auto bo = Make(p.problem, FastOptions(20));
  std::vector<PointResult> results = EvaluateBatch(p, bo->Ask());
  results.back().id = 99;
  EXPECT_EQ(bo->Tell(results).code(), absl::StatusCode::kInvalidArgument);
  results.pop_back();
  EXPECT_EQ(bo->Tell(results).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(bo->Generation(), 0);
}

TEST(BayesianOptimizer, StopsAfterMaxEvaluationsTrimmingTheLastBatch) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(11);
  o.batch_size = 4;
  auto bo = Make(p.problem, o);
  const std::vector<CandidatePoint> asked = RunToDone(*bo, p);
  EXPECT_EQ(asked.size(), 11u);  // 5 + 4 + 2
  EXPECT_EQ(bo->Generation(), 3);
  EXPECT_TRUE(bo->Done());
  EXPECT_TRUE(bo->Ask().empty());
  EXPECT_EQ(bo->Hyperparameters().size(), 1u);
}

TEST(BayesianOptimizer, ResultsToldInAnyOrderGiveTheSameCandidates) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(17);
  o.batch_size = 3;
  auto in_order = Make(p.problem, o);
  auto shuffled = Make(p.problem, o);
  Random shuffle(5);
  while (!in_order->Done()) {
    const std::vector<CandidatePoint> a = in_order->Ask();
    const std::vector<CandidatePoint> b = shuffled->Ask();
    ExpectSameCandidates(a, b);
    std::vector<PointResult> results = EvaluateBatch(p, b);
    ASSERT_TRUE(in_order->Tell(results).ok());
    test_util::Shuffle(results, shuffle);
    std::reverse(results.begin(), results.end());
    ASSERT_TRUE(shuffled->Tell(results).ok());
  }
  EXPECT_EQ(in_order->Checkpoint(), shuffled->Checkpoint());
}

// The forecast stored with a proposal is the fitted GP's posterior there, recomputed here
// from the observations and the reported hyperparameters (R&W eq. 2.25-2.26). For the second
// and third points of a batch the Kriging believer's GP would give a smaller sd; the forecast
// must not be that one.
TEST(BayesianOptimizer, ModelChosenPointsCarryTheFittedGpsForecastAndTheDesignNone) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(20);
  o.batch_size = 3;
  auto bo = Make(p.problem, o);
  const std::vector<CandidatePoint> design = bo->Ask();
  for (const CandidatePoint& c : design) EXPECT_FALSE(c.prediction.has_value()) << c.id;
  ASSERT_TRUE(bo->Tell(EvaluateBatch(p, design)).ok());
  ASSERT_TRUE(bo->Tell(EvaluateBatch(p, bo->Ask())).ok());

  const std::vector<CandidatePoint> batch = bo->Ask();
  ASSERT_EQ(batch.size(), 3u);
  const std::vector<Individual>& seen = bo->Observations();
  Eigen::MatrixXd x(seen.size(), 2);
  Eigen::VectorXd y(seen.size());
  for (size_t r = 0; r < seen.size(); ++r) {
    x.row(r) = ToUnit(p.problem.variables, seen[r].x).transpose();
    y[r] = seen[r].objectives[0];
  }
  ASSERT_EQ(bo->Hyperparameters().size(), 1u);
  const GaussianProcess gp(x, y, bo->Hyperparameters()[0]);
  GaussianProcess believer = gp;  // the GP the batch's later points were chosen with
  for (const CandidatePoint& c : batch) {
    ASSERT_TRUE(c.prediction.has_value()) << c.id;
    ASSERT_EQ(c.prediction->mean.size(), 1u);
    ASSERT_EQ(c.prediction->sd.size(), 1u);
    const Eigen::VectorXd u = ToUnit(p.problem.variables, c.x);
    const GpPrediction expected = gp.Predict(u);
    const double sd = std::sqrt(expected.variance);
    EXPECT_NEAR(c.prediction->mean[0], expected.mean, 1e-9 * (1.0 + std::abs(expected.mean)));
    EXPECT_NEAR(c.prediction->sd[0], sd, 1e-9 * (1.0 + sd));
    EXPECT_GT(c.prediction->sd[0], 0.0);
    if (c.id != batch.front().id) {  // the believed points shrank the believer's sd here
      EXPECT_LT(std::sqrt(believer.Predict(u).variance), (1.0 - 1e-6) * sd) << c.id;
    }
    believer.AddPoint(u, believer.Predict(u).mean);
  }
}

TEST(BayesianOptimizer, RestoreOnAFreshInstanceContinuesBitIdentically) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(16);
  o.batch_size = 2;
  auto original = Make(p.problem, o);
  for (int g = 0; g < 3; ++g) {
    ASSERT_TRUE(original->Tell(EvaluateBatch(p, original->Ask())).ok());
  }
  // One checkpoint between Tells, one with a batch outstanding.
  const std::string told = original->Checkpoint();
  const std::vector<CandidatePoint> outstanding = original->Ask();
  const std::string asked = original->Checkpoint();

  auto from_told = Make(p.problem, o);
  ASSERT_TRUE(from_told->Restore(told).ok());
  auto from_asked = Make(p.problem, o);
  ASSERT_TRUE(from_asked->Restore(asked).ok());
  EXPECT_EQ(from_told->Generation(), 3);
  ExpectSameCandidates(from_told->Ask(), outstanding);
  ExpectSameCandidates(from_asked->Ask(), outstanding);

  const std::vector<CandidatePoint> rest = RunToDone(*original, p);
  ExpectSameCandidates(RunToDone(*from_told, p), rest);
  ExpectSameCandidates(RunToDone(*from_asked, p), rest);
  EXPECT_EQ(from_told->Checkpoint(), original->Checkpoint());
  ASSERT_EQ(from_told->Hyperparameters().size(), 1u);
  EXPECT_EQ(from_told->Hyperparameters()[0], original->Hyperparameters()[0]);
}

TEST(BayesianOptimizer, RestoreRefusesACheckpointOfOtherOptionsOrGarbage) {
  const TestProblem p = BraninProblem();
  auto bo = Make(p.problem, FastOptions(10));
  ASSERT_TRUE(bo->Tell(EvaluateBatch(p, bo->Ask())).ok());
  auto other = Make(p.problem, FastOptions(10, 2));
  const absl::Status s = other->Restore(bo->Checkpoint());
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("seed"));
  EXPECT_EQ(other->Restore("{not json").code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(other->Generation(), 0);
}

// Branin whose evaluation fails (a diverged simulation) wherever x1 > 5, which holds one of its
// three minima.
TestProblem FailingBranin() {
  TestProblem p = BraninProblem();
  p.evaluate = [](const std::vector<double>& x, PointResult& r) {
    if (x[0] > 5.0) {
      r.ok = false;
      return;
    }
    r.objectives = {bayesian_test::Branin(x[0], x[1])};
  };
  return p;
}

TEST(BayesianOptimizer, FailedEvaluationsStayOffTheFrontAndTheirRegionIsAvoided) {
  const TestProblem p = FailingBranin();
  auto bo = Make(p.problem, FastOptions(30));
  RunToDone(*bo, p);
  int failed_after_design = 0;
  for (const Individual& o : bo->Observations()) {
    if (o.id >= 5 && !o.ok) ++failed_after_design;
  }
  // Half the box fails; a model that learnt nothing from failures would keep landing there.
  EXPECT_LE(failed_after_design, 5) << "of 25 model-based proposals";
  const std::vector<FrontMember> front = bo->Front();
  ASSERT_EQ(front.size(), 1u);
  EXPECT_LE(front[0].x[0], 5.0);
  EXPECT_LT(front[0].objectives[0], 0.6);  // the minimum at (pi, 2.275) is still reachable
}

TEST(BayesianOptimizer, EveryEvaluationFailingLeavesAnEmptyFrontAndRandomProposals) {
  TestProblem p = BraninProblem();
  p.evaluate = [](const std::vector<double>&, PointResult& r) { r.ok = false; };
  auto bo = Make(p.problem, FastOptions(9));
  const std::vector<CandidatePoint> asked = RunToDone(*bo, p);
  EXPECT_EQ(asked.size(), 9u);
  EXPECT_TRUE(bo->Front().empty());
  EXPECT_TRUE(bo->Hyperparameters().empty());  // never had data to fit
}

TEST(BayesianOptimizer, NonFiniteObjectivesAreTreatedAsFailures) {
  const TestProblem p = BraninProblem();
  auto bo = Make(p.problem, FastOptions(10));
  std::vector<PointResult> results = EvaluateBatch(p, bo->Ask());
  results[2].objectives[0] = std::nan("");
  ASSERT_TRUE(bo->Tell(results).ok());
  EXPECT_FALSE(bo->Observations()[2].ok);
  EXPECT_EQ(bo->Ask().size(), 1u);
}

TEST(BayesianOptimizer, BatchesHoldDistinctPoints) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(21);
  o.batch_size = 4;
  auto bo = Make(p.problem, o);
  ASSERT_TRUE(bo->Tell(EvaluateBatch(p, bo->Ask())).ok());
  while (!bo->Done()) {
    const std::vector<CandidatePoint> batch = bo->Ask();
    for (size_t i = 0; i < batch.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        const double dx = std::abs(batch[i].x[0] - batch[j].x[0]) / 15.0;
        const double dy = std::abs(batch[i].x[1] - batch[j].x[1]) / 15.0;
        EXPECT_GT(std::max(dx, dy), 1e-4) << "ids " << batch[j].id << ", " << batch[i].id;
      }
    }
    ASSERT_TRUE(bo->Tell(EvaluateBatch(p, batch)).ok());
  }
}

TEST(BayesianOptimizer, IntegerAndLevelVariablesAreProposedOnTheirValues) {
  TestProblem p;
  p.problem.variables = {Variable{"teeth", 3.0, 12.0, true, {}},
                         Variable{"spring", 10.0, 40.0, false, {10.0, 15.0, 25.0, 40.0}},
                         Variable{"damping", 0.0, 1.0, false, {}}};
  p.evaluate = [](const std::vector<double>& x, PointResult& r) {
    r.objectives = {std::pow(x[0] - 7.0, 2) + std::pow(x[1] - 25.0, 2) / 50.0 +
                    std::pow(x[2] - 0.3, 2)};
  };
  auto bo = Make(p.problem, FastOptions(25));
  for (const CandidatePoint& c : RunToDone(*bo, p)) {
    EXPECT_EQ(c.x[0], std::round(c.x[0])) << c.id;
    EXPECT_THAT((std::vector<double>{10.0, 15.0, 25.0, 40.0}), ::testing::Contains(c.x[1])) << c.id;
  }
  const std::vector<FrontMember> front = bo->Front();
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(front[0].x[0], 7.0);
  EXPECT_EQ(front[0].x[1], 25.0);
}

std::vector<std::pair<std::vector<double>, PointResult>> EarlierStudy(const TestProblem& p, int n) {
  Random rng(77);
  std::vector<std::pair<std::vector<double>, PointResult>> prior;
  int64_t id = 1000;
  for (std::vector<double>& x : LatinHypercubeDesign(p.problem.variables, n, rng)) {
    PointResult r;
    r.id = id++;
    p.evaluate(x, r);
    prior.emplace_back(std::move(x), r);
  }
  return prior;
}

TEST(BayesianOptimizer, SeedWithEnoughPointsReplacesTheInitialDesignAndTravelsInCheckpoints) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(8);
  o.batch_size = 2;
  auto warm = Make(p.problem, o);
  ASSERT_TRUE(warm->Seed(EarlierStudy(p, 12)).ok());
  const std::vector<CandidatePoint> first = warm->Ask();
  EXPECT_EQ(first.size(), 2u);  // model-based at once: 12 prior points exceed the design of 5
  EXPECT_EQ(first.front().id, 0);
  EXPECT_EQ(warm->Hyperparameters().size(), 1u);
  EXPECT_EQ(warm->Seed(EarlierStudy(p, 2)).code(), absl::StatusCode::kFailedPrecondition);

  // The prior travels in the checkpoint: a restored copy proposes the same.
  auto restored = Make(p.problem, o);
  ASSERT_TRUE(restored->Restore(warm->Checkpoint()).ok());
  ExpectSameCandidates(RunToDone(*restored, p), RunToDone(*warm, p));
  // The front holds this study's own evaluations only.
  ASSERT_EQ(warm->Front().size(), 1u);
  EXPECT_LT(warm->Front()[0].id, 8);
  EXPECT_EQ(warm->Observations().size(), 8u);
}

// Surveyed (seeds 1-6): 10 evaluations after a 30-point prior reach 0.399-0.405 (optimum
// 0.397887); the same 10 without the prior 1.09-4.10.
TEST(BayesianOptimizer, WarmStartedRunBeatsAColdOneOfTheSameBudget) {
  const TestProblem p = BraninProblem();
  for (uint64_t seed : {1, 2}) {
    BayesianOptions o = FastOptions(10, seed);
    o.batch_size = 2;
    auto warm = Make(p.problem, o);
    ASSERT_TRUE(warm->Seed(EarlierStudy(p, 30)).ok());
    RunToDone(*warm, p);
    auto cold = Make(p.problem, o);
    RunToDone(*cold, p);
    const double w = warm->Front()[0].objectives[0];
    EXPECT_LT(w, 0.45) << "seed " << seed;
    EXPECT_LT(w, cold->Front()[0].objectives[0]) << "seed " << seed;
  }
}

TEST(BayesianOptimizer, AFewSeedPointsOnlyShrinkTheInitialDesign) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(8);
  o.batch_size = 2;
  auto partly = Make(p.problem, o);
  ASSERT_TRUE(partly->Seed(EarlierStudy(p, 3)).ok());
  EXPECT_EQ(partly->Ask().size(), 2u);  // 5 - 3
}

TEST(BayesianOptimizer, SeedRefusesMalformedPriorPointsNamingTheEntry) {
  const TestProblem p = BraninProblem();
  auto bo = Make(p.problem, FastOptions(8));
  std::vector<std::pair<std::vector<double>, PointResult>> prior = EarlierStudy(p, 3);
  prior[1].first.push_back(0.0);
  absl::Status s = bo->Seed(prior);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("prior[1]"));
  prior = EarlierStudy(p, 3);
  prior[2].second.objectives.push_back(1.0);
  s = bo->Seed(prior);
  EXPECT_THAT(std::string(s.message()), HasSubstr("prior[2]"));
  EXPECT_EQ(bo->Ask().size(), 5u);  // nothing was added
}

TEST(BayesianOptimizer, CappedGpSubsetStaysDeterministicAndStillImproves) {
  const TestProblem p = BraninProblem();
  BayesianOptions o = FastOptions(40);
  o.max_gp_points = 12;
  o.refit_interval = 2;
  auto a = Make(p.problem, o);
  auto b = Make(p.problem, o);
  ExpectSameCandidates(RunToDone(*a, p), RunToDone(*b, p));
  ASSERT_EQ(a->Front().size(), 1u);
  EXPECT_LT(a->Front()[0].objectives[0], 1.0);
}

TEST(BayesianOptimizer, ThreeObjectivesGiveANonDominatedFeasibleFront) {
  const test_util::Benchmark b = test_util::MakeBenchmark("dtlz2", 4);
  ASSERT_EQ(b.problem.num_objectives, 3);
  BayesianOptions o = FastOptions(24);
  o.mc_samples = 32;
  o.batch_size = 2;
  auto bo = Make(b.problem, o);
  test_util::RunStudy(*bo, b);
  const std::vector<FrontMember> front = bo->Front();
  ASSERT_GE(front.size(), 3u);
  for (const FrontMember& m : front) {
    for (const FrontMember& n : front) EXPECT_FALSE(ParetoDominates(n.objectives, m.objectives));
  }
}

}  // namespace
}  // namespace sprung::coordinator
