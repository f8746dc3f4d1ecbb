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

TEST(LinearOutputs, AppendBlockGivesEvaluatesValuesBitForBitForAnyNumberOfSamples) {
  // The header promises the same sums in the same order, so equality, not closeness.
  std::unique_ptr<DynamicModel> model = testing::BuildModel(testing::Spec("half_car"));
  const ChannelDrive none[2] = {};
  ModelRhs rhs(*model, none);
  std::vector<int> all(model->num_outputs());
  for (int k = 0; k < model->num_outputs(); ++k) all[k] = k;
  std::optional<LinearOutputs> linear = LinearOutputs::Probe(rhs, all);
  ASSERT_TRUE(linear.has_value());
  const int cols = linear->columns();
  ASSERT_EQ(cols, 4 + 2 * 2);  // z = [q; q'] of two DOFs, then u and u' of two inputs
  for (const int count : {1, 4, 13}) {  // a partial chunk, one chunk, chunks and a tail
    const int stride = count + 3;
    std::vector<double> w(static_cast<size_t>(cols) * stride);
    for (size_t i = 0; i < w.size(); ++i) w[i] = std::sin(0.7 * static_cast<double>(i)) * 0.1;
    std::vector<std::vector<double>> records(all.size(), std::vector<double>{42.0});
    linear->AppendBlock(w.data(), stride, count, &records);
    std::vector<double> sample(cols), out(all.size());
    for (int i = 0; i < count; ++i) {
      for (int j = 0; j < cols; ++j) sample[j] = w[j * stride + i];
      linear->Evaluate(sample.data(), sample.data() + 4, sample.data() + 6, out.data());
      for (size_t k = 0; k < all.size(); ++k) {
        ASSERT_EQ(records[k].size(), 1u + count);
        EXPECT_EQ(records[k][1 + i], out[k]) << "count " << count << " sample " << i;
      }
    }
    EXPECT_EQ(records[0][0], 42.0);  // appended, not overwritten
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
