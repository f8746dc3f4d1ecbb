#include "coordinator/identification/virtual_iteration.h"

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/testing/virtual_iteration.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// The road under a linear quarter car, reconstructed from the body acceleration it caused:
// the response error must start at 1 (zero input), fall with every iteration and end below
// 2 % of the target's RMS.
TEST(VirtualIterationTest, ReconstructsTheRoadOfALinearQuarterCarFromItsBodyAcceleration) {
  absl::StatusOr<VirtualIterationResult> r =
      testing::IterateOnNoise({"quarter_car", {}, {}}, "road", "body_acc");
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->steps.empty());
  EXPECT_DOUBLE_EQ(r->steps[0].error, 1.0);  // zero input: nothing of the target reproduced
  testing::ExpectConvergesBelowTwoPercent(*r);
}

TEST(VirtualIterationTest, RefusesRaggedTargets) {
  VirtualIterationProblem p;
  p.model = {"quarter_car", {}, {}};
  p.sample_rate = 100;
  p.inputs = {"road"};
  p.outputs = {"body_acc", "wheel_acc"};
  p.targets = {std::vector<double>(600, 0.0), std::vector<double>(500, 0.0)};
  InProcessEvaluator evaluator(1);
  const absl::Status s = VirtualIteration(p, evaluator).status();
  EXPECT_TRUE(absl::IsInvalidArgument(s));
  EXPECT_NE(s.message().find("targets[1]"), std::string::npos) << s;
}

}  // namespace
}  // namespace sprung::coordinator::identification
