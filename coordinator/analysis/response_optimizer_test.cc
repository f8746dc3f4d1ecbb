#include "coordinator/analysis/response_optimizer.h"

#include <cmath>

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

// y = 14 + 3 A + 2 B + 1 AB in coded units (the 2^2 of doe_analysis_test.cc).
DoeFit TwoByTwoFit() {
  DoeData data;
  data.factor_names = {"A", "B"};
  data.factors = {{100, 5}, {200, 5}, {100, 7}, {200, 7}};
  data.response = {10, 14, 12, 20};
  return AnalyzeDoe(data, {}).value();
}

ResponseGoal Goal(const std::string& name, const DoeFit& fit, DesirabilityGoal kind) {
  ResponseGoal goal;
  goal.name = name;
  goal.fit = &fit;
  goal.goal = kind;
  return goal;
}

TEST(ResponseOptimizer, MinimisingAMultilinearModelFindsTheBestCorner) {
  const DoeFit fit = TwoByTwoFit();
  ResponseGoal goal = Goal("y", fit, DesirabilityGoal::kMinimize);
  const ResponseOptimum optimum = OptimizeResponses({goal}).value();
  EXPECT_EQ(optimum.coded, (std::vector<double>{-1, -1}));
  EXPECT_EQ(optimum.natural, (std::vector<double>{100, 5}));
  EXPECT_NEAR(optimum.predicted[0], 10, 1e-12);
  EXPECT_DOUBLE_EQ(optimum.composite, 1.0);
}

TEST(ResponseOptimizer, ATargetInsideTheRangeIsHitOnTheFittedSurface) {
  const DoeFit fit = TwoByTwoFit();
  ResponseGoal goal = Goal("y", fit, DesirabilityGoal::kTarget);
  goal.target = 15.3;
  const ResponseOptimum optimum = OptimizeResponses({goal}).value();
  EXPECT_NEAR(optimum.predicted[0], 15.3, 1e-6);
  EXPECT_NEAR(optimum.composite, 1.0, 1e-6);
  for (double c : optimum.coded) {
    EXPECT_GE(c, -1.0);
    EXPECT_LE(c, 1.0);
  }
}

// Two opposed goals on the same surface balance where both desirabilities are equal: y
// minimised over [10, 20] and maximised over [10, 20] give d1 = (20 - y) / 10 and
// d2 = (y - 10) / 10, so D = sqrt(d1 d2) peaks at y = 15 with D = 0.5.
TEST(ResponseOptimizer, OpposedGoalsMeetInTheMiddle) {
  const DoeFit fit = TwoByTwoFit();
  ResponseGoal low = Goal("y", fit, DesirabilityGoal::kMinimize);
  ResponseGoal high = Goal("y", fit, DesirabilityGoal::kMaximize);
  const ResponseOptimum optimum = OptimizeResponses({low, high}).value();
  EXPECT_NEAR(optimum.predicted[0], 15, 1e-6);
  EXPECT_NEAR(optimum.composite, 0.5, 1e-9);
}

TEST(ResponseOptimizer, RefusesATargetGoalWithoutATarget) {
  const DoeFit fit = TwoByTwoFit();
  absl::StatusOr<ResponseOptimum> optimum =
      OptimizeResponses({Goal("rc", fit, DesirabilityGoal::kTarget)});
  ASSERT_EQ(optimum.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(optimum.status().message().find("goals[0] (rc)"), std::string::npos);
}

}  // namespace
}  // namespace sprung::analysis
