// The determinism contract of algorithm.h, checked for every algorithm the factory builds.
#include <string>
#include <vector>

#include "coordinator/algorithms/factory/factory.h"
#include "coordinator/algorithms/state_codec.h"
#include "coordinator/algorithms/test_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using test_util::MakeBenchmark;
using test_util::RunStudy;

struct Setup {
  std::string algorithm;
  std::string benchmark;
  int dimension;
};

AlgorithmOptions SmallOptions(const std::string& name, uint64_t seed) {
  AlgorithmOptions o;
  o.name = name;
  o.nsga2.population_size = 20;
  o.nsga2.generations = 12;
  o.nsga2.num_islands = 2;
  o.nsga2.migration_interval = 3;
  o.nsga2.seed = seed;
  o.miga.num_islands = 3;
  o.miga.subpopulation_size = 8;
  o.miga.generations = 12;
  o.miga.migration_interval = 3;
  o.miga.seed = seed;
  // Small enough to run in a second: the contract does not depend on the model's quality.
  o.bayesian.max_evaluations = 21;
  o.bayesian.batch_size = 3;
  o.bayesian.initial_points = 6;
  o.bayesian.hyper_starts = 1;
  o.bayesian.hyper_max_evaluations = 30;
  o.bayesian.num_candidates = 200;
  o.bayesian.refine_starts = 1;
  o.bayesian.refine_max_evaluations = 30;
  o.bayesian.seed = seed;
  return o;
}

class Determinism : public ::testing::TestWithParam<Setup> {
 protected:
  std::unique_ptr<Algorithm> Make(uint64_t seed = 5) {
    absl::StatusOr<std::unique_ptr<Algorithm>> a =
        CreateAlgorithm(bench_.problem, SmallOptions(GetParam().algorithm, seed));
    EXPECT_TRUE(a.ok()) << a.status();
    return std::move(a).value();
  }
  test_util::Benchmark bench_ = MakeBenchmark(GetParam().benchmark, GetParam().dimension);
};

// Bit patterns, so -0.0 vs 0.0 or a last-ulp difference counts.
std::vector<std::string> Fingerprint(const std::vector<CandidatePoint>& points) {
  std::vector<std::string> out;
  for (const CandidatePoint& c : points) {
    std::string s = std::to_string(c.id) + "/" + std::to_string(c.island) + ":";
    for (double x : c.x) s += DoubleToHex(x);
    out.push_back(s);
  }
  return out;
}

std::vector<std::string> Fingerprint(const std::vector<FrontMember>& front) {
  std::vector<std::string> out;
  for (const FrontMember& m : front) {
    std::string s = std::to_string(m.id) + ":";
    for (double x : m.x) s += DoubleToHex(x);
    for (double f : m.objectives) s += DoubleToHex(f);
    out.push_back(s);
  }
  return out;
}

TEST_P(Determinism, SameSeedGivesIdenticalCandidateSequences) {
  std::unique_ptr<Algorithm> a = Make();
  std::unique_ptr<Algorithm> b = Make();
  const std::vector<CandidatePoint> asked = RunStudy(*a, bench_);
  EXPECT_EQ(Fingerprint(asked), Fingerprint(RunStudy(*b, bench_)));
  EXPECT_EQ(Fingerprint(a->Front()), Fingerprint(b->Front()));
  EXPECT_FALSE(a->Front().empty());
  std::unique_ptr<Algorithm> other = Make(6);
  EXPECT_NE(Fingerprint(asked), Fingerprint(RunStudy(*other, bench_)))
      << "a different seed should explore differently";
}

TEST_P(Determinism, ShuffledResultOrderGivesIdenticalFronts) {
  std::unique_ptr<Algorithm> in_order = Make();
  std::unique_ptr<Algorithm> shuffled = Make();
  Random shuffle_rng(99);
  const std::vector<CandidatePoint> a = RunStudy(*in_order, bench_);
  const std::vector<CandidatePoint> b = RunStudy(*shuffled, bench_, 1 << 30, &shuffle_rng);
  EXPECT_EQ(Fingerprint(a), Fingerprint(b));
  EXPECT_EQ(Fingerprint(in_order->Front()), Fingerprint(shuffled->Front()));
  EXPECT_EQ(in_order->Checkpoint(), shuffled->Checkpoint());
}

TEST_P(Determinism, RestoredCheckpointContinuesToTheIdenticalFinalFront) {
  std::unique_ptr<Algorithm> straight = Make();
  const std::vector<CandidatePoint> all = RunStudy(*straight, bench_);

  std::unique_ptr<Algorithm> first = Make();
  std::vector<CandidatePoint> resumed = RunStudy(*first, bench_, 5);
  const std::string checkpoint = first->Checkpoint();
  first.reset();
  std::unique_ptr<Algorithm> second = Make();
  ASSERT_TRUE(second->Restore(checkpoint).ok());
  EXPECT_EQ(second->Generation(), 5);
  EXPECT_EQ(second->Checkpoint(), checkpoint) << "restore then checkpoint is the identity";
  const std::vector<CandidatePoint> rest = RunStudy(*second, bench_);
  resumed.insert(resumed.end(), rest.begin(), rest.end());
  EXPECT_EQ(Fingerprint(all), Fingerprint(resumed));
  EXPECT_EQ(Fingerprint(straight->Front()), Fingerprint(second->Front()));
}

TEST_P(Determinism, CheckpointBetweenAskAndTellReasksTheSameBatch) {
  std::unique_ptr<Algorithm> a = Make();
  RunStudy(*a, bench_, 2);
  const std::vector<CandidatePoint> batch = a->Ask();
  std::unique_ptr<Algorithm> b = Make();
  ASSERT_TRUE(b->Restore(a->Checkpoint()).ok());
  EXPECT_EQ(Fingerprint(b->Ask()), Fingerprint(batch));
  ASSERT_TRUE(a->Tell(test_util::EvaluateAll(bench_, batch)).ok());
  ASSERT_TRUE(b->Tell(test_util::EvaluateAll(bench_, batch)).ok());
  EXPECT_EQ(a->Checkpoint(), b->Checkpoint());
}

TEST_P(Determinism, RestoreRefusesACheckpointOfOtherOptionsAndLeavesTheInstanceAlone) {
  std::unique_ptr<Algorithm> a = Make();
  RunStudy(*a, bench_, 2);
  std::unique_ptr<Algorithm> other_seed = Make(6);
  const std::string before = other_seed->Checkpoint();
  const absl::Status s = other_seed->Restore(a->Checkpoint());
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("\"seed\""), std::string::npos) << s;
  EXPECT_EQ(other_seed->Checkpoint(), before);
  EXPECT_EQ(Make()->Restore("{\"format\": 3}").code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Make()->Restore("not json").code(), absl::StatusCode::kInvalidArgument);
}

TEST_P(Determinism, TellRejectsUnknownMissingRepeatedAndMisshapenResults) {
  std::unique_ptr<Algorithm> a = Make();
  EXPECT_EQ(a->Tell({}).code(), absl::StatusCode::kInvalidArgument) << "nothing asked yet";
  const std::vector<CandidatePoint> batch = a->Ask();
  const std::vector<PointResult> good = test_util::EvaluateAll(bench_, batch);
  const std::string before = a->Checkpoint();
  auto expect_refused = [&](std::vector<PointResult> results, const std::string& words) {
    const absl::Status s = a->Tell(results);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << words;
    EXPECT_NE(s.message().find(words), std::string::npos) << s;
    EXPECT_EQ(a->Checkpoint(), before) << "a refused Tell changes nothing";
  };
  std::vector<PointResult> r = good;
  r[0].id = 1000;
  expect_refused(r, "id 1000 is not in the outstanding batch");
  r = good;
  r[1].id = r[0].id;
  expect_refused(r, "repeated");
  r = good;
  r.pop_back();
  expect_refused(r, "no result for id");
  r = good;
  r[2].objectives.push_back(1.0);
  expect_refused(r, "objectives");
  r = good;
  r[2].violations.push_back(0.0);
  expect_refused(r, "violations");
  EXPECT_TRUE(a->Tell(good).ok());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, Determinism,
                         ::testing::Values(Setup{"nsga2", "zdt1", 6},
                                           Setup{"nsga2", "binh_korn", 2},
                                           Setup{"miga", "rastrigin", 5},
                                           Setup{"bayesian", "rastrigin", 3},
                                           Setup{"bayesian", "binh_korn", 2}),
                         [](const auto& info) {
                           return info.param.algorithm + "_" + info.param.benchmark;
                         });

TEST(CreateAlgorithm, RefusesAnUnknownNameListingTheKnownOnes) {
  Problem p;
  p.variables = {Variable{"a", 0.0, 1.0, false, {}}};
  AlgorithmOptions o;
  o.name = "simplex";
  const auto a = CreateAlgorithm(p, o);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("nsga2, miga, bayesian"), std::string::npos) << a.status();
  o.name = "nsga";
  EXPECT_NE(CreateAlgorithm(p, o).status().message().find("did you mean 'nsga2'?"),
            std::string::npos);
  o.name = "miga";
  o.miga.elite_size = -1;
  EXPECT_NE(CreateAlgorithm(p, o).status().message().find("elite_size"), std::string::npos);
}

}  // namespace
}  // namespace sprung::coordinator
