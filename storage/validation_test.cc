#include "storage/validation.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::storage {
namespace {

using ::testing::HasSubstr;

TEST(ValidateEvaluationFilter, AcceptsNoStatusAndTheThreeStoredOnes) {
  EXPECT_TRUE(ValidateEvaluationFilter({}).ok());
  for (const char* status : {"ok", "invalid", "failed"}) {
    EvaluationFilter filter;
    filter.status = status;
    EXPECT_TRUE(ValidateEvaluationFilter(filter).ok()) << status;
  }
}

TEST(ValidateEvaluationFilter, RefusesAnUnknownStatusNamingTheFieldAndTheNearest) {
  EvaluationFilter filter;
  filter.status = "OK";  // stored statuses are lower case
  const absl::Status s = ValidateEvaluationFilter(filter);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("status: unknown evaluation status 'OK'"));
  EXPECT_THAT(s.message(), HasSubstr("did you mean 'ok'?"));
  filter.status = "faild";
  EXPECT_THAT(ValidateEvaluationFilter(filter).message(), HasSubstr("did you mean 'failed'?"));
}

TEST(ValidateGenerationCommit, ChecksTheCheckpointsGenerationOnlyWhenThereIsOne) {
  GenerationCommit commit;
  commit.study_id = "s1";
  commit.generation = 2;
  EXPECT_TRUE(ValidateGenerationCommit(commit).ok());
  commit.checkpoint = CheckpointRecord{2, "state"};
  EXPECT_TRUE(ValidateGenerationCommit(commit).ok());
  commit.checkpoint->generation = 1;
  const absl::Status s = ValidateGenerationCommit(commit);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("GenerationCommit.checkpoint.generation (1)"));
}

}  // namespace
}  // namespace sprung::storage
