#include "cli/request_flags.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::cli {
namespace {

using ::testing::HasSubstr;

sim::Catalogue OneModel(bool dynamic) {
  sim::Catalogue catalogue;
  sim::ModelInfo model;
  model.name = "quarter_car";
  model.dynamic = dynamic;
  model.outputs = {{"body_acc", "m/s^2", ""}, {"susp_travel", "m", ""}};
  catalogue.models.push_back(model);
  return catalogue;
}

TEST(RequestFlags, AssignmentNeedsANameAndAFiniteNumber) {
  auto ok = ParseAssignment("--set", "ks=2.5e4");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->first, "ks");
  EXPECT_EQ(ok->second, 25000.0);
  EXPECT_THAT(ParseAssignment("--set", "ks=soft").status().message(), HasSubstr("ks"));
  EXPECT_FALSE(ParseAssignment("--set", "=1").ok());
  EXPECT_FALSE(ParseAssignment("--set", "ks").ok());
  EXPECT_FALSE(ParseAssignment("--set", "ks=inf").ok());
}

TEST(RequestFlags, BandMetricsGetDistinctNames) {
  auto low = ParseMetricFlag("body_acc:psd_band:0.5:4");
  auto high = ParseMetricFlag("body_acc:psd_band:4:8");
  ASSERT_TRUE(low.ok() && high.ok());
  EXPECT_EQ(low->f_low(), 0.5);
  EXPECT_EQ(high->f_high(), 8.0);
  EXPECT_NE(low->name(), high->name());
  EXPECT_FALSE(ParseMetricFlag("body_acc").ok());
  EXPECT_FALSE(ParseMetricFlag("body_acc:psd_band:4:8:9").ok());
}

TEST(RequestFlags, AThirdFieldIsTheIso2631Weighting) {
  auto wk = ParseMetricFlag("body_acc:weighted_rms:wk");
  ASSERT_TRUE(wk.ok()) << wk.status();
  EXPECT_EQ(wk->kind(), "weighted_rms");
  EXPECT_EQ(wk->weighting(), "wk");
  EXPECT_EQ(wk->name(), "body_acc/weighted_rms_wk");
}

TEST(RequestFlags, FlagsBuildOneCandidateWithDefaultRmsMetrics) {
  RequestFlags flags;
  flags.model = "quarter_car";
  flags.excitation = "iso8608";
  flags.road_class = "C";
  flags.sets = {"ks=30000"};
  auto request = BuildRequest(flags, OneModel(true));
  ASSERT_TRUE(request.ok()) << request.status();
  ASSERT_EQ(request->scenarios_size(), 1);
  EXPECT_EQ(request->scenarios(0).excitation().road_class(), "C");
  EXPECT_EQ(request->scenarios(0).speed(), 20.0);
  ASSERT_EQ(request->metrics_size(), 2);
  EXPECT_EQ(request->metrics(0).kind(), "rms");
  ASSERT_EQ(request->candidates_size(), 1);
  EXPECT_EQ(request->candidates(0).parameters().at("ks"), 30000.0);
}

TEST(RequestFlags, DynamicModelWithoutScenarioNamesExcitation) {
  RequestFlags flags;
  flags.model = "quarter_car";
  auto request = BuildRequest(flags, OneModel(true));
  EXPECT_EQ(request.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(request.status().message(), HasSubstr("--excitation"));
}

TEST(RequestFlags, StaticModelNeedsNoScenarioAndDefaultsToValue) {
  RequestFlags flags;
  flags.model = "quarter_car";
  auto request = BuildRequest(flags, OneModel(false));
  ASSERT_TRUE(request.ok()) << request.status();
  EXPECT_EQ(request->scenarios_size(), 0);
  EXPECT_EQ(request->metrics(0).kind(), "value");
}

}  // namespace
}  // namespace sprung::cli
