#include "coordinator/metered_store/metered_study_store.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/memory/memory_study_store.h"

namespace sprung::coordinator {
namespace {

using ::testing::HasSubstr;

storage::EvaluationRecord Evaluation(int64_t id, const std::string& status) {
  storage::EvaluationRecord e;
  e.eval_id = id;
  e.status = status;
  e.objectives = {1.0};
  return e;
}

TEST(MeteredStudyStore, CountsStoredEvaluationsByOutcomeAndTimesEachCommit) {
  storage::MemoryStudyStore memory;
  metrics::Registry registry;
  MeteredStudyStore store(&memory, &registry);
  storage::StudyRecord study;
  study.id = "s1";
  ASSERT_TRUE(store.CreateStudy(study).ok());
  storage::GenerationCommit commit;
  commit.study_id = "s1";
  commit.generation = 0;
  commit.evaluations = {Evaluation(1, "ok"), Evaluation(2, "ok"), Evaluation(3, "failed"),
                        Evaluation(4, "invalid"), Evaluation(5, "ok")};
  ASSERT_TRUE(store.CommitGeneration(commit).ok());
  const std::string text = registry.Exposition();
  EXPECT_THAT(text, HasSubstr("sprung_evaluations_total{status=\"ok\"} 3\n"));
  EXPECT_THAT(text, HasSubstr("sprung_evaluations_total{status=\"failed\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("sprung_db_write_seconds_count{op=\"commit_generation\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("sprung_db_write_seconds_count{op=\"create_study\"} 1\n"));
  // The wrapped store holds what was written.
  auto stored = memory.ListEvaluations("s1", {});
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->size(), 5u);
}

TEST(MeteredStudyStore, AFailedCommitCountsAnErrorAndNoEvaluations) {
  storage::MemoryStudyStore memory;
  metrics::Registry registry;
  MeteredStudyStore store(&memory, &registry);
  storage::GenerationCommit commit;
  commit.study_id = "unknown";  // NOT_FOUND from the store
  commit.evaluations = {Evaluation(1, "ok")};
  EXPECT_FALSE(store.CommitGeneration(commit).ok());
  const std::string text = registry.Exposition();
  EXPECT_THAT(text, HasSubstr("sprung_evaluations_total{status=\"ok\"} 0\n"));
  EXPECT_THAT(text, HasSubstr("sprung_db_write_errors_total{op=\"commit_generation\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("sprung_db_write_seconds_count{op=\"commit_generation\"} 1\n"));
}

}  // namespace
}  // namespace sprung::coordinator
