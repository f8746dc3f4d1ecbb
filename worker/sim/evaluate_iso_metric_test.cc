// The evaluate pipeline hands a total_value metric the records of its three outputs, in order.
#include <cmath>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/evaluate_test_util.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;
using testing::MakeCandidate;
using testing::QuarterCarSine;

MetricSpec Metric(std::string name, std::string kind, std::string output, std::string weighting) {
  MetricSpec m;
  m.name = std::move(name);
  m.kind = std::move(kind);
  m.output = std::move(output);
  m.weighting = std::move(weighting);
  m.t_start = 6.0;
  return m;
}

TEST(EvaluateIsoMetrics, TotalValueIsTheRootSumOfSquaresOfItsAxesWeightedRmsInOutputOrder) {
  // A 3 Hz road sine under the quarter car; "x" = body_acc (Wd), "y" = wheel_acc (Wd),
  // "z" = body_acc (Wk). Factors 1,0,0 / 0,1,0 / 0,0,1 pick one axis each, so a wrong record
  // order shows up as a mismatch with the per-axis weighted_rms.
  EvaluateInput in = QuarterCarSine(3.0, 0.01, 10.0);
  in.metrics.clear();
  const std::string axes = "body_acc,wheel_acc,body_acc";
  in.metrics.push_back(Metric("x_wd", "weighted_rms", "body_acc", "wd"));
  in.metrics.push_back(Metric("y_wd", "weighted_rms", "wheel_acc", "wd"));
  in.metrics.push_back(Metric("z_wk", "weighted_rms", "body_acc", "wk"));
  in.metrics.push_back(Metric("only_x", "total_value", axes, "1,0,0"));
  in.metrics.push_back(Metric("only_y", "total_value", axes, "0,1,0"));
  in.metrics.push_back(Metric("only_z", "total_value", axes, "0,0,1"));
  in.metrics.push_back(Metric("health", "total_value", axes, "health"));
  absl::StatusOr<std::unique_ptr<PreparedRequest>> prepared = Prepare(in);
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  const CandidateResult r = (*prepared)->Evaluate(MakeCandidate("c", {}));
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  const auto& m = r.metrics;
  ASSERT_GT(m.at("x_wd"), 0.0);
  EXPECT_NE(m.at("x_wd"), m.at("y_wd"));
  EXPECT_DOUBLE_EQ(m.at("only_x"), m.at("x_wd"));
  EXPECT_DOUBLE_EQ(m.at("only_y"), m.at("y_wd"));
  EXPECT_DOUBLE_EQ(m.at("only_z"), m.at("z_wk"));
  EXPECT_NEAR(m.at("health"), std::hypot(1.4 * m.at("x_wd"), 1.4 * m.at("y_wd"), m.at("z_wk")),
              1e-12 * m.at("health"));
}

TEST(EvaluateIsoMetrics, TotalValueWithAnUnknownAxisOutputNamesTheOutputField) {
  EvaluateInput in = QuarterCarSine(3.0, 0.01, 10.0);
  in.metrics = {Metric("av", "total_value", "body_acc,seat_y,body_acc", "")};
  absl::StatusOr<std::unique_ptr<PreparedRequest>> prepared = Prepare(in);
  ASSERT_FALSE(prepared.ok());
  EXPECT_EQ(prepared.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(prepared.status().message()),
              HasSubstr("metrics[0].output: unknown output 'seat_y'"));
}

}  // namespace
}  // namespace sprung::sim
