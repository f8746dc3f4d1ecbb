#include "coordinator/http/view/surrogate_view.h"

#include <cmath>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace sprung::view {
namespace {

v1::StudySpec OneObjective() {
  v1::StudySpec spec;
  spec.add_objectives()->set_name("comfort");
  return spec;
}

v1::StoredEvaluation Row(int64_t id, const std::string& status, double observed,
                         std::vector<double> mean, std::vector<double> sd) {
  v1::StoredEvaluation e;
  e.set_eval_id(id);
  e.set_generation(static_cast<int>(id / 2));
  e.set_status(status);
  e.add_objectives(observed);
  for (double v : mean) e.mutable_prediction()->add_mean(v);
  for (double v : sd) e.mutable_prediction()->add_sd(v);
  return e;
}

// Errors 0.5, -1.0, 3.0 against sds 1, 1, 1: the first two within 1.96 sd, the third not;
// RMSE sqrt((0.25 + 1 + 9) / 3), RMS sd 1. The failed row is drawn but not scored.
TEST(SurrogateAccumulator, ScoresEachForecastAgainstItsResultByHand) {
  SurrogateAccumulator acc(OneObjective());
  acc.Add(Row(4, "ok", 2.5, {2.0}, {1.0}));
  acc.Add(Row(5, "ok", 1.0, {2.0}, {1.0}));
  acc.Add(Row(6, "failed", 0.0, {2.0}, {0.5}));
  acc.Add(Row(7, "ok", 5.0, {2.0}, {1.0}));
  const nlohmann::json j = acc.ToJson();
  ASSERT_EQ(j["points"].size(), 4u);
  EXPECT_EQ(j["points"][0]["eval_id"], 4);
  EXPECT_EQ(j["points"][0]["generation"], 2);
  EXPECT_EQ(j["points"][0]["observed"], nlohmann::json({2.5}));
  EXPECT_EQ(j["points"][0]["mean"], nlohmann::json({2.0}));
  EXPECT_EQ(j["points"][0]["sd"], nlohmann::json({1.0}));
  EXPECT_TRUE(j["points"][2]["observed"].is_null());
  ASSERT_EQ(j["calibration"].size(), 1u);
  const nlohmann::json& c = j["calibration"][0];
  EXPECT_EQ(c["name"], "comfort");
  EXPECT_EQ(c["forecasts"], 3);
  EXPECT_EQ(c["within_95"], 2);
  EXPECT_DOUBLE_EQ(c["coverage"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c["rmse"].get<double>(), std::sqrt(10.25 / 3.0));
  EXPECT_DOUBLE_EQ(c["rms_sd"].get<double>(), 1.0);
}

// 1.96 sd is the edge: an error of 1.95 sd is inside, 1.97 sd outside.
TEST(SurrogateAccumulator, TheIntervalIsTheNormals95PercentOne) {
  SurrogateAccumulator acc(OneObjective());
  acc.Add(Row(0, "ok", 1.95, {0.0}, {1.0}));
  acc.Add(Row(1, "ok", -1.97, {0.0}, {1.0}));
  EXPECT_EQ(acc.ToJson()["calibration"][0]["within_95"], 1);
}

TEST(SurrogateAccumulator, RowsWithoutAForecastOrOfTheWrongSizeAreLeftOut) {
  v1::StudySpec spec = OneObjective();
  spec.add_objectives()->set_name("travel");
  SurrogateAccumulator acc(spec);
  v1::StoredEvaluation none;
  none.set_status("ok");
  none.add_objectives(1.0);
  none.add_objectives(2.0);
  acc.Add(none);                                 // the initial design: no forecast
  acc.Add(Row(1, "ok", 1.0, {1.0}, {0.1}));      // one value for two objectives
  const nlohmann::json j = acc.ToJson();
  EXPECT_TRUE(j["points"].empty());
  ASSERT_EQ(j["calibration"].size(), 2u);
  EXPECT_EQ(j["calibration"][1]["name"], "travel");
  EXPECT_EQ(j["calibration"][1]["forecasts"], 0);
  EXPECT_TRUE(j["calibration"][1]["coverage"].is_null());
  EXPECT_TRUE(j["calibration"][1]["rmse"].is_null());
}

}  // namespace
}  // namespace sprung::view
