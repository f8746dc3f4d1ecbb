// The outputs of a linear model as one matrix (linear_outputs.h): the same values as the
// model's general Outputs, and no matrix for outputs that are not linear.
#include "worker/sim/solver/linear_outputs.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

TEST(LinearOutputs, GiveTheModelsOwnOutputsOfTheQuarterCarWithinRounding) {
  std::unique_ptr<DynamicModel> model = testing::BuildModel(testing::Spec("quarter_car"));
  const ChannelDrive none{};
  ModelRhs rhs(*model, {&none, 1});
  std::vector<int> all(model->num_outputs());
  for (int k = 0; k < model->num_outputs(); ++k) all[k] = k;
  std::optional<LinearOutputs> linear = LinearOutputs::Probe(rhs, all);
  ASSERT_TRUE(linear.has_value());
  // A state and inputs unlike the probe's points.
  const double z[4] = {0.012, -0.004, 0.31, -0.77}, u[1] = {0.008}, ud[1] = {-0.19};
  std::vector<double> out(all.size());
  linear->Evaluate(z, u, ud, out.data());
  const std::vector<double>& expected = rhs.Outputs(0.0, z, u, ud);
  for (size_t k = 0; k < all.size(); ++k) {
    EXPECT_NEAR(out[k], expected[k], 1e-12 * std::max(1.0, std::abs(expected[k])))
        << "output " << k;
  }
}

// One mass on a spring to ground whose second output is q^2: not linear.
class SquareOutput final : public DynamicModel {
 public:
  SquareOutput() : DynamicModel({"q"}, Eigen::MatrixXd::Constant(1, 1, 1.0), {}, Spring(), 2) {}
  void Outputs(const Snapshot& s, double* out) const override {
    out[0] = s.q[0];
    out[1] = s.q[0] * s.q[0];
  }

 private:
  static std::vector<ModelConnection> Spring() {
    std::vector<ModelConnection> c;
    c.push_back({Connection("mount"), {1.0}, {}});
    c[0].forces.Add(std::make_unique<LinearSpring>(10.0));
    return c;
  }
};

TEST(LinearOutputs, AreRefusedForAnOutputThatIsNotLinear) {
  const SquareOutput model;
  ModelRhs rhs(model, {});
  const int linear_only[] = {0}, both[] = {0, 1};
  EXPECT_TRUE(LinearOutputs::Probe(rhs, linear_only).has_value());
  EXPECT_FALSE(LinearOutputs::Probe(rhs, both).has_value());
}

}  // namespace
}  // namespace sprung::sim
