#include "proto/json/study_json.h"

#include "gtest/gtest.h"

namespace sprung::study_json {
namespace {

TEST(EvaluationToJson, HasAStepOnlyWhenTheEvaluationHasOne) {
  v1::StoredEvaluation e;
  e.set_eval_id(7);
  e.set_generation(2);
  e.set_island(1);
  e.set_status("ok");
  nlohmann::json search = EvaluationToJson(e);
  EXPECT_FALSE(search.contains("step")) << search.dump();
  EXPECT_EQ(search["island"], 1);
  EXPECT_EQ(search.size(), 11u);  // the keys of before there was a step

  e.set_island(0);
  e.set_step(0);  // the nominal model: set, and so written
  nlohmann::json identification = EvaluationToJson(e);
  ASSERT_TRUE(identification.contains("step")) << identification.dump();
  EXPECT_EQ(identification["step"], 0);
  EXPECT_EQ(identification["island"], 0);
  e.set_step(3);
  EXPECT_EQ(EvaluationToJson(e)["step"], 3);
}

TEST(EvaluationToJson, HasAPredictionOnlyWhenTheModelMadeOne) {
  v1::StoredEvaluation e;
  e.set_status("ok");
  e.add_objectives(0.75);
  EXPECT_FALSE(EvaluationToJson(e).contains("prediction"));
  e.mutable_prediction()->add_mean(0.5);
  e.mutable_prediction()->add_sd(0.125);
  const nlohmann::json j = EvaluationToJson(e);
  ASSERT_TRUE(j.contains("prediction")) << j.dump();
  EXPECT_EQ(j["prediction"], nlohmann::json::parse(R"({"mean": [0.5], "sd": [0.125]})"));
}

}  // namespace
}  // namespace sprung::study_json
