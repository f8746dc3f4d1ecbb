// The StudyStore contract, part 2: CommitGeneration, fronts, checkpoints, evaluation queries
// and concurrent writers.
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "gmock/gmock.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage::contract {
namespace {

// Bit-for-bit equality, so NaN equals NaN and -0.0 differs from 0.0.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

int64_t CountEvaluations(StudyStore& store, const std::string& study_id) {
  absl::StatusOr<std::vector<EvaluationRecord>> all = store.ListEvaluations(study_id, {});
  return all.ok() ? static_cast<int64_t>(all->size()) : -1;
}

TEST_P(StudyStoreContract, CommittingAGenerationTwiceStoresEachEvaluationOnce) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 10);
  commit.evaluations[3].status = "failed";
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  commit.front->hypervolume = 9.0;  // the retry's front and checkpoint replace the first ones
  commit.checkpoint->state = "second";
  commit.evaluations[0].worker = "another worker";  // ...but stored evaluations are kept
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  EXPECT_EQ(CountEvaluations(*store_, "s1"), 10);
  StudyRecord study = *store_->GetStudy("s1");
  EXPECT_EQ(study.evaluations_done, 10);
  EXPECT_EQ(study.evaluations_failed, 1);
  EXPECT_EQ(study.generation, 0);
  EXPECT_EQ((*store_->ListEvaluations("s1", {}))[0].worker, "worker-1:50051");
  EXPECT_EQ((*store_->GetFront("s1", 0))->hypervolume, 9.0);
  EXPECT_EQ((*store_->LatestCheckpoint("s1"))->state, "second");
}

TEST_P(StudyStoreContract, ACommitThatOverlapsAnEarlierOneAddsOnlyTheNewEvaluations) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 0, 1, 10)).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 1, 6, 10)).ok());  // ids 6..15
  EXPECT_EQ(CountEvaluations(*store_, "s1"), 15);
  EXPECT_EQ(store_->GetStudy("s1")->evaluations_done, 15);
  EXPECT_EQ(store_->GetStudy("s1")->generation, 1);
}

TEST_P(StudyStoreContract, AStateChangeCarriedByACommitIsStoredWithItsGeneration) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kWaiting, "waiting: no worker").ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 4);
  commit.state = GenerationCommit::StateChange{StudyState::kRunning, "running"};
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  StudyRecord study = *store_->GetStudy("s1");
  EXPECT_EQ(study.state, StudyState::kRunning);
  EXPECT_EQ(study.message, "running");
  EXPECT_GT(study.started_at_ms, 0);  // the rules of UpdateStudyState
  EXPECT_EQ(study.generation, 0);
  // Without one, a commit leaves the state as it was.
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kWaiting, "waiting again").ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 1, 5, 4)).ok());
  EXPECT_EQ(store_->GetStudy("s1")->state, StudyState::kWaiting);
  EXPECT_EQ(store_->GetStudy("s1")->message, "waiting again");
}

TEST_P(StudyStoreContract, AnInvalidCommitStoresNothing) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit duplicate_ids = MakeCommit("s1", 0, 1, 5);
  duplicate_ids.evaluations[4].eval_id = 1;
  EXPECT_EQ(store_->CommitGeneration(duplicate_ids).code(), absl::StatusCode::kInvalidArgument);
  GenerationCommit wrong_checkpoint = MakeCommit("s1", 2, 1, 5);
  wrong_checkpoint.checkpoint->generation = 1;
  EXPECT_EQ(store_->CommitGeneration(wrong_checkpoint).code(), absl::StatusCode::kInvalidArgument);
  GenerationCommit wrong_front = MakeCommit("s1", 2, 1, 5);
  wrong_front.front->generation = 3;
  wrong_front.state = GenerationCommit::StateChange{StudyState::kRunning, "running"};
  EXPECT_EQ(store_->CommitGeneration(wrong_front).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CountEvaluations(*store_, "s1"), 0);
  EXPECT_EQ(store_->GetStudy("s1")->state, StudyState::kPending);
  EXPECT_FALSE(store_->LatestCheckpoint("s1")->has_value());
  EXPECT_FALSE(store_->GetFront("s1", std::nullopt)->has_value());
  EXPECT_EQ(store_->GetStudy("s1")->generation, -1);
}

TEST_P(StudyStoreContract, ACommitForAnUnknownStudyStoresNothing) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_EQ(store_->CommitGeneration(MakeCommit("s2", 0, 1, 5)).code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(CountEvaluations(*store_, "s1"), 0);
  EXPECT_EQ(store_->GetStudy("s1")->evaluations_done, 0);
}

TEST_P(StudyStoreContract, LatestCheckpointIsThatOfTheHighestGeneration) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_FALSE(store_->LatestCheckpoint("s1")->has_value());
  GenerationCommit g0 = MakeCommit("s1", 0, 1, 2);
  g0.checkpoint->state = std::string("\0\x01\xfe binary", 10);
  ASSERT_TRUE(store_->CommitGeneration(g0).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 2, 10, 2)).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 1, 20, 2)).ok());  // late, lower
  absl::StatusOr<std::optional<CheckpointRecord>> latest = store_->LatestCheckpoint("s1");
  ASSERT_TRUE(latest.ok()) << latest.status();
  ASSERT_TRUE(latest->has_value());
  EXPECT_EQ((*latest)->generation, 2);
  EXPECT_EQ((*latest)->state, "state of generation 2");
  EXPECT_EQ(store_->GetStudy("s1")->generation, 2);
}

TEST_P(StudyStoreContract, CheckpointBytesRoundTripExactly) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 1);
  commit.checkpoint->state.clear();
  for (int b = 0; b < 256; ++b) commit.checkpoint->state.push_back(static_cast<char>(b));
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  EXPECT_EQ((*store_->LatestCheckpoint("s1"))->state, commit.checkpoint->state);
}

TEST_P(StudyStoreContract, ACommitWithoutACheckpointLeavesTheLatestCheckpointAsItWas) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit bare = MakeCommit("s1", 0, 1, 2);
  bare.checkpoint.reset();
  bare.front.reset();
  ASSERT_TRUE(store_->CommitGeneration(bare).ok());
  EXPECT_FALSE(store_->LatestCheckpoint("s1")->has_value());
  EXPECT_EQ(store_->GetStudy("s1")->generation, 0);
  EXPECT_EQ(CountEvaluations(*store_, "s1"), 2);
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 1, 10, 2)).ok());
  GenerationCommit later = MakeCommit("s1", 2, 20, 2);
  later.checkpoint.reset();
  ASSERT_TRUE(store_->CommitGeneration(later).ok());
  absl::StatusOr<std::optional<CheckpointRecord>> latest = store_->LatestCheckpoint("s1");
  ASSERT_TRUE(latest.ok() && latest->has_value()) << latest.status();
  EXPECT_EQ((*latest)->generation, 1);
  EXPECT_EQ((*latest)->state, "state of generation 1");
  EXPECT_EQ(store_->GetStudy("s1")->generation, 2);
  // Retrying generation 1 without its checkpoint keeps the stored one.
  GenerationCommit retry = MakeCommit("s1", 1, 10, 2);
  retry.checkpoint.reset();
  ASSERT_TRUE(store_->CommitGeneration(retry).ok());
  EXPECT_EQ((*store_->LatestCheckpoint("s1"))->state, "state of generation 1");
}

TEST_P(StudyStoreContract, AnEvaluationsStepRoundTripsAndIsUnsetUnlessGiven) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 4);
  commit.evaluations[0].step = 0;  // the nominal model: set, not to be confused with unset
  commit.evaluations[1].step = 3;
  commit.evaluations[2].step = 2147483647;
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  absl::StatusOr<std::vector<EvaluationRecord>> stored = store_->ListEvaluations("s1", {});
  ASSERT_TRUE(stored.ok()) << stored.status();
  ASSERT_EQ(stored->size(), 4u);
  EXPECT_EQ((*stored)[0].step, std::optional<int>(0));
  EXPECT_EQ((*stored)[1].step, std::optional<int>(3));
  EXPECT_EQ((*stored)[2].step, std::optional<int>(2147483647));
  EXPECT_EQ((*stored)[3].step, std::nullopt);
  for (size_t i = 0; i < stored->size(); ++i) {
    EXPECT_EQ((*stored)[i].island, commit.evaluations[i].island) << i;  // independent of step
  }
  // Pagination and filters return the step too.
  EvaluationFilter page;
  page.after_eval_id = 1;
  page.limit = 1;
  EXPECT_EQ(store_->ListEvaluations("s1", page)->at(0).step, std::optional<int>(3));
}

// Values chosen to need all 17 significant digits, a negative mean (a maximised objective)
// and a zero sd (a model certain at a point it knows).
TEST_P(StudyStoreContract, AnEvaluationsPredictionRoundTripsExactlyAndIsUnsetUnlessGiven) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 3);
  commit.evaluations[0].prediction = PredictionRecord{{0.1 + 0.2, -1.0 / 3.0}, {1e-300, 0.0}};
  commit.evaluations[2].prediction = PredictionRecord{{12345.678901234567}, {2.5}};
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  absl::StatusOr<std::vector<EvaluationRecord>> stored = store_->ListEvaluations("s1", {});
  ASSERT_TRUE(stored.ok()) << stored.status();
  ASSERT_EQ(stored->size(), 3u);
  ASSERT_TRUE((*stored)[0].prediction.has_value());
  EXPECT_EQ((*stored)[0].prediction->mean, commit.evaluations[0].prediction->mean);
  EXPECT_EQ((*stored)[0].prediction->sd, commit.evaluations[0].prediction->sd);
  EXPECT_FALSE((*stored)[1].prediction.has_value());
  ASSERT_TRUE((*stored)[2].prediction.has_value());
  EXPECT_EQ((*stored)[2].prediction->mean, commit.evaluations[2].prediction->mean);
  EXPECT_EQ((*stored)[2].prediction->sd, commit.evaluations[2].prediction->sd);

  // A malformed one is refused naming the entry, and nothing of its commit is stored.
  GenerationCommit bad = MakeCommit("s1", 1, 10, 2);
  bad.evaluations[1].prediction = PredictionRecord{{1.0}, {-0.5}};
  const absl::Status refused = store_->CommitGeneration(bad);
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.message(), ::testing::HasSubstr("evaluations[1].prediction[0]"));
  EXPECT_EQ(store_->ListEvaluations("s1", {})->size(), 3u);
}

TEST_P(StudyStoreContract, FrontIsReturnedByGenerationOrTheLatest) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_FALSE(store_->GetFront("s1", std::nullopt)->has_value());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 0, 1, 4)).ok());
  GenerationCommit no_front = MakeCommit("s1", 1, 10, 4);
  no_front.front.reset();
  ASSERT_TRUE(store_->CommitGeneration(no_front).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 2, 20, 4)).ok());
  absl::StatusOr<std::optional<FrontRecord>> latest = store_->GetFront("s1", std::nullopt);
  ASSERT_TRUE(latest.ok() && latest->has_value()) << latest.status();
  EXPECT_EQ((*latest)->generation, 2);
  EXPECT_EQ((*latest)->eval_ids, (std::vector<int64_t>{20, 21}));
  EXPECT_EQ((*latest)->hypervolume, 2.5);
  absl::StatusOr<std::optional<FrontRecord>> first = store_->GetFront("s1", 0);
  ASSERT_TRUE(first.ok() && first->has_value()) << first.status();
  EXPECT_EQ((*first)->eval_ids, (std::vector<int64_t>{1, 2}));
  EXPECT_FALSE(store_->GetFront("s1", 1)->has_value());
  EXPECT_FALSE(store_->GetFront("s1", 7)->has_value());
}

TEST_P(StudyStoreContract, EvaluationsRoundTripEveryDoubleExactly) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -0.0,
                                      5e-324,
                                      1.7976931348623157e308,
                                      2.2250738585072014e-308,
                                      1e19,
                                      123456789.123456789,
                                      nan,
                                      inf,
                                      -inf};
  GenerationCommit commit = MakeCommit("s1", 0, 1, 1);
  EvaluationRecord& e = commit.evaluations[0];
  e.objectives = values;
  e.constraints = {};
  e.params.clear();
  e.metrics.clear();
  for (size_t i = 0; i < values.size(); ++i) {
    if (values[i] == 0.0) continue;  // JSON numbers have no negative zero; float8[] does
    e.params["p" + std::to_string(i)] = values[i];
    e.metrics["m" + std::to_string(i)] = values[i];
  }
  e.sim_ms = 1.0 / 7.0;
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  absl::StatusOr<std::vector<EvaluationRecord>> stored = store_->ListEvaluations("s1", {});
  ASSERT_TRUE(stored.ok()) << stored.status();
  ASSERT_EQ(stored->size(), 1u);
  const EvaluationRecord& got = (*stored)[0];
  ASSERT_EQ(got.objectives.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_TRUE(SameBits(got.objectives[i], values[i]) ||
                (std::isnan(got.objectives[i]) && std::isnan(values[i])))
        << i << ": " << got.objectives[i];
  }
  EXPECT_TRUE(got.constraints.empty());
  ASSERT_EQ(got.params.size(), e.params.size());
  for (const auto& [name, value] : e.params) {
    EXPECT_TRUE(SameBits(got.params.at(name), value) ||
                (std::isnan(value) && std::isnan(got.params.at(name))))
        << name;
    EXPECT_TRUE(SameBits(got.metrics.at("m" + name.substr(1)), value) || std::isnan(value));
  }
  EXPECT_TRUE(SameBits(got.sim_ms, 1.0 / 7.0));
  EXPECT_EQ(got.island, e.island);
  EXPECT_GT(got.created_at_ms, 0);
}

TEST_P(StudyStoreContract, EvaluationsAreFilteredByGenerationAndStatus) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  for (int g = 0; g < 3; ++g) {
    GenerationCommit commit = MakeCommit("s1", g, 100 * g, 10);
    commit.evaluations[2].status = "failed";
    commit.evaluations[5].status = "invalid";
    ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  }
  EvaluationFilter gen1;
  gen1.generation = 1;
  absl::StatusOr<std::vector<EvaluationRecord>> g1 = store_->ListEvaluations("s1", gen1);
  ASSERT_TRUE(g1.ok()) << g1.status();
  ASSERT_EQ(g1->size(), 10u);
  EXPECT_EQ(g1->front().eval_id, 100);
  EXPECT_EQ(g1->back().eval_id, 109);
  EvaluationFilter failed;
  failed.status = "failed";
  absl::StatusOr<std::vector<EvaluationRecord>> f = store_->ListEvaluations("s1", failed);
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_EQ(f->size(), 3u);
  EXPECT_EQ((*f)[1].eval_id, 102);
  EvaluationFilter both = gen1;
  both.status = "invalid";
  EXPECT_EQ(store_->ListEvaluations("s1", both)->size(), 1u);
  EXPECT_EQ(store_->GetStudy("s1")->evaluations_failed, 6);
  both.generation = 9;
  EXPECT_TRUE(store_->ListEvaluations("s1", both)->empty());
  EvaluationFilter negative;
  negative.limit = -1;
  EXPECT_EQ(store_->ListEvaluations("s1", negative).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST_P(StudyStoreContract, KeysetPaginationVisitsEveryEvaluationOnceInIdOrder) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 0, 50, 25)).ok());
  ASSERT_TRUE(store_->CommitGeneration(MakeCommit("s1", 1, 0, 25)).ok());  // lower ids later
  std::vector<int64_t> seen;
  EvaluationFilter page;
  page.limit = 7;
  for (int pages = 0; pages < 100; ++pages) {
    absl::StatusOr<std::vector<EvaluationRecord>> batch = store_->ListEvaluations("s1", page);
    ASSERT_TRUE(batch.ok()) << batch.status();
    ASSERT_LE(batch->size(), 7u);
    if (batch->empty()) break;
    for (const EvaluationRecord& e : *batch) seen.push_back(e.eval_id);
    page.after_eval_id = batch->back().eval_id;
  }
  std::vector<int64_t> want;
  for (int64_t id = 0; id < 25; ++id) want.push_back(id);
  for (int64_t id = 50; id < 75; ++id) want.push_back(id);
  EXPECT_EQ(seen, want);
}

TEST_P(StudyStoreContract, SeveralThreadsCommittingAtOnceLoseNothing) {
  constexpr int kThreads = 4;
  constexpr int kGenerations = 8;
  constexpr int kPerGeneration = 50;
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("shared")).ok());
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_TRUE(store_->CreateStudy(MakeStudy("own" + std::to_string(t))).ok());
  }
  std::vector<absl::Status> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int g = 0; g < kGenerations && results[t].ok(); ++g) {
        // Every thread writes its own study, and all of them the same generations of the
        // shared study (as a coordinator and its retry might).
        results[t] = store_->CommitGeneration(
            MakeCommit("own" + std::to_string(t), g, g * kPerGeneration, kPerGeneration));
        if (results[t].ok()) {
          results[t] =
              store_->CommitGeneration(MakeCommit("shared", g, g * kPerGeneration, kPerGeneration));
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const absl::Status& status : results) EXPECT_TRUE(status.ok()) << status;
  for (int t = 0; t < kThreads; ++t) {
    const std::string id = "own" + std::to_string(t);
    EXPECT_EQ(CountEvaluations(*store_, id), kGenerations * kPerGeneration);
    EXPECT_EQ(store_->GetStudy(id)->evaluations_done, kGenerations * kPerGeneration);
  }
  EXPECT_EQ(CountEvaluations(*store_, "shared"), kGenerations * kPerGeneration);
  EXPECT_EQ(store_->GetStudy("shared")->evaluations_done, kGenerations * kPerGeneration);
  EXPECT_EQ(store_->GetStudy("shared")->generation, kGenerations - 1);
}

}  // namespace
}  // namespace sprung::storage::contract
