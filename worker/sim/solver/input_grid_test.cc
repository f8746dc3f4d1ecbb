// Inputs sampled once on the step grid (input_grid.h): a run that reads them from a shared
// grid gives the samples of one that evaluates its excitations itself, bit for bit (the header
// promises the same values at the same times), for RK4 and exact steps, delayed channels and
// inputs whose rate jumps at the step ends; the cache shares a grid only between equal drives
// and steps, and stays within its bound.
#include "worker/sim/solver/input_grid.h"

#include <cmath>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Method = SolverOptions::Method;

// A triangle wave of period 0.05 s whose corners fall on 1 kHz steps: its rate jumps there, and
// the left limit takes the slope before the corner (what a measured series does).
class Triangle final : public Excitation {
 public:
  double Displacement(double t) const override {
    const double phase = std::fmod(std::max(t, 0.0), 0.05) / 0.05;
    return 0.02 * (phase < 0.5 ? phase : 1.0 - phase);
  }
  double Velocity(double t) const override { return Slope(t, false); }
  bool RateJumps() const override { return true; }
  void SampleBefore(double t, double* displacement, double* velocity) const override {
    *displacement = Displacement(t);
    *velocity = Slope(t, true);
  }

 private:
  static double Slope(double t, bool before) {
    if (t < 0.0 || (before && t == 0.0)) return 0.0;
    double phase = std::fmod(t, 0.05) / 0.05;
    if (before && (phase == 0.0 || phase == 0.5)) phase = phase == 0.0 ? 0.99 : 0.49;
    return phase < 0.5 ? 0.4 : -0.4;
  }
};

std::vector<std::vector<double>> Records(const DynamicModel& model,
                                     std::span<const ChannelDrive> drives, Method method,
                                     InputGridCache* cache) {
  SolverOptions options;
  options.method = method;
  std::vector<int> outputs(model.num_outputs());
  for (int k = 0; k < model.num_outputs(); ++k) outputs[k] = k;
  std::vector<std::vector<double>> records;
  EXPECT_TRUE(Simulate(model, drives, 1.5, 200.0, outputs, &records, options, cache).ok());
  return records;
}

TEST(InputGrid, RunsReadingTheSharedGridGiveTheSamplesOfRunsThatSampleTheirInputsBitForBit) {
  std::unique_ptr<DynamicModel> model = testing::BuildModel(testing::Spec("half_car"));
  const testing::TestSine sine(0.01, 2.0 * M_PI * 3.0);
  const Triangle triangle;
  for (const bool jumps : {false, true}) {
    const Excitation* e = jumps ? static_cast<const Excitation*>(&triangle) : &sine;
    // The rear channel delayed as a wheelbase over a speed would.
    const ChannelDrive drives[] = {{e, 0.0}, {e, 0.137}};
    for (const Method method : {Method::kRungeKutta4, Method::kExact}) {
      SCOPED_TRACE(std::string(MethodName(method)) + (jumps ? ", rate jumps" : ", smooth"));
      InputGridCache cache;
      const auto expected = Records(*model, drives, method, nullptr);
      // Twice: the first run builds the grid, the second reads the one already there.
      for (int pass = 0; pass < 2; ++pass) {
        const auto got = Records(*model, drives, method, &cache);
        ASSERT_EQ(got.size(), expected.size());
        for (size_t k = 0; k < got.size(); ++k) {
          ASSERT_EQ(got[k].size(), expected[k].size());
          for (size_t i = 0; i < got[k].size(); ++i) {
            ASSERT_EQ(got[k][i], expected[k][i]) << "output " << k << " sample " << i;
          }
        }
      }
    }
  }
}

TEST(InputGrid, TheCacheSharesAGridOnlyBetweenEqualDrivesAndSteps) {
  std::unique_ptr<DynamicModel> model = testing::BuildModel(testing::Spec("half_car"));
  const testing::TestSine sine(0.01, 10.0);
  const ChannelDrive a[] = {{&sine, 0.0}, {&sine, 0.1}}, b[] = {{&sine, 0.0}, {&sine, 0.12}};
  ModelRhs rhs_a(*model, a), rhs_a2(*model, a), rhs_b(*model, b);
  InputGridCache cache;
  const auto first = cache.Get(rhs_a, 1e-3, 100, false);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(cache.Get(rhs_a2, 1e-3, 100, false), first);  // another run, the same drives
  EXPECT_NE(cache.Get(rhs_b, 1e-3, 100, false), first);   // another delay
  EXPECT_NE(cache.Get(rhs_a, 5e-4, 100, false), first);   // another step
  EXPECT_NE(cache.Get(rhs_a, 1e-3, 100, true), first);    // midpoints too
  // Its values are the excitation's at the step ends.
  double u[2], ud[2];
  rhs_a.Inputs(37 * 1e-3 + 1e-3, u, ud);
  EXPECT_EQ(first->end_u(37)[1], u[1]);
  EXPECT_EQ(first->end_ud(37)[0], ud[0]);
}

TEST(InputGrid, AGridBeyondTheCachesBoundIsNotBuiltAndTheRunSamplesItsInputsItself) {
  std::unique_ptr<DynamicModel> model = testing::BuildModel(testing::Spec("half_car"));
  const testing::TestSine sine(0.01, 10.0);
  const ChannelDrive drives[] = {{&sine, 0.0}, {&sine, 0.1}};
  ModelRhs rhs(*model, drives);
  // 100 steps of two inputs with midpoints: 100 * 8 doubles.
  EXPECT_EQ(InputGrid::Bytes(2, 100, true, false), 6400u);
  InputGridCache small(6399);
  EXPECT_EQ(small.Get(rhs, 1e-3, 100, true), nullptr);
  InputGridCache exact_fit(6400);
  EXPECT_NE(exact_fit.Get(rhs, 1e-3, 100, true), nullptr);
  EXPECT_EQ(exact_fit.Get(rhs, 1e-3, 101, true), nullptr);  // the bound is for all grids
  const auto expected = Records(*model, drives, Method::kRungeKutta4, nullptr);
  EXPECT_EQ(Records(*model, drives, Method::kRungeKutta4, &small), expected);
}

}  // namespace
}  // namespace sprung::sim
