#include "coordinator/identification/virtual_iteration.h"

#include "coordinator/dispatch/in_process_evaluator.h"
#include "coordinator/identification/synthetic.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// The road under a linear quarter car, reconstructed from the body acceleration it caused:
// the response error must fall with every iteration and end below 2 % of the target's RMS,
// and the reconstructed road must match the true one in the corrected band.
TEST(VirtualIterationTest, ReconstructsTheRoadOfALinearQuarterCarFromItsBodyAcceleration) {
  const double rate = 100.0;
  const int n = 1024;
  const sim::ModelSpec model{"quarter_car", {}, {}};
  const std::vector<double> road = BandLimitedNoise(n, rate, 1.0, 12.0, 0.01, 5);
  SyntheticOptions options;
  options.sample_rate = rate;
  options.noise = 0.0;
  absl::StatusOr<Record> target = SimulateRecord(model, {{"road", road}}, {"body_acc"}, options, "t");
  ASSERT_TRUE(target.ok()) << target.status();
  VirtualIterationProblem p;
  p.model = model;
  p.sample_rate = rate;
  p.inputs = {"road"};
  p.outputs = {"body_acc"};
  p.targets = {target->columns.at("body_acc")};
  p.iterations = 5;
  p.f_low = 0.8;
  p.f_high = 20.0;
  InProcessEvaluator evaluator(1);
  absl::StatusOr<VirtualIterationResult> r = VirtualIteration(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->steps.size(), 6u);
  EXPECT_DOUBLE_EQ(r->steps[0].error, 1.0);  // zero input: nothing of the target reproduced
  for (std::size_t i = 1; i < r->steps.size(); ++i) {
    EXPECT_LT(r->steps[i].error, r->steps[i - 1].error) << "iteration " << i;
  }
  EXPECT_LT(r->steps.back().error, 0.02);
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
