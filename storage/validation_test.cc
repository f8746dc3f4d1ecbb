#include "storage/validation.h"

#include <cmath>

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

TEST(ValidateGenerationCommit, RefusesAPredictionWithUnpairedOrNonFiniteValuesNamingTheEntry) {
  GenerationCommit commit;
  commit.study_id = "s1";
  commit.evaluations.resize(2);
  commit.evaluations[0].eval_id = 0;
  commit.evaluations[1].eval_id = 1;
  commit.evaluations[1].prediction = PredictionRecord{{0.5, 2.0}, {0.1, 0.0}};
  EXPECT_TRUE(ValidateGenerationCommit(commit).ok());

  commit.evaluations[1].prediction->sd.pop_back();
  absl::Status s = ValidateGenerationCommit(commit);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("evaluations[1].prediction: needs one sd per mean, has 2"));

  commit.evaluations[1].prediction = PredictionRecord{{0.5, 2.0}, {0.1, -0.2}};
  EXPECT_THAT(ValidateGenerationCommit(commit).message(), HasSubstr("evaluations[1].prediction[1]"));
  commit.evaluations[1].prediction = PredictionRecord{{NAN}, {0.1}};
  EXPECT_THAT(ValidateGenerationCommit(commit).message(), HasSubstr("must be finite"));
  commit.evaluations[1].prediction = PredictionRecord{};
  EXPECT_FALSE(ValidateGenerationCommit(commit).ok());
}

}  // namespace
}  // namespace sprung::storage
