// The exact method (linear_step.h) against what is known exactly: a cubic input is followed
// without error at any step, and a sine input's steady state is the closed-form transfer
// function of the quarter car's linear equations.
#include "worker/sim/solver/linear_step.h"

#include <cmath>
#include <complex>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/models/topology.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Method = SolverOptions::Method;
using testing::BuildModel;

int Output(const char* name) { return testing::OutputIndex("quarter_car", name); }

// u = a t^3 + b t^2 + c t for t >= 0, 0 before: a cubic piece with its exact rate.
class Cubic final : public Excitation {
 public:
  double Displacement(double t) const override {
    return t < 0.0 ? 0.0 : t * (kC + t * (kB + t * kA));
  }
  double Velocity(double t) const override {
    return t < 0.0 ? 0.0 : kC + t * (2.0 * kB + t * 3.0 * kA);
  }

 private:
  static constexpr double kA = 0.02, kB = -0.03, kC = 0.01;
};

std::vector<std::vector<double>> Simulated(const DynamicModel& model, const Excitation& input,
                                           double duration, double rate,
                                           const SolverOptions& options,
                                           SimulationSummary* summary = nullptr) {
  const ChannelDrive drive{&input, 0.0};
  const int outputs[] = {Output("body_disp"), Output("wheel_acc"), Output("tyre_force")};
  std::vector<std::vector<double>> r;
  SimulationSummary s = Simulate(model, {&drive, 1}, duration, rate, outputs, &r, options);
  EXPECT_TRUE(s.ok()) << s.message;
  if (summary != nullptr) *summary = s;
  return r;
}

TEST(ExactSteps, FollowACubicInputWithoutErrorWhateverTheStep) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  ASSERT_TRUE(IsLinearModel(*model));
  Cubic input;
  SolverOptions coarse, fine;
  coarse.method = fine.method = Method::kExact;
  coarse.hold_step = 0.05;  // one step per 20 Hz sample: 4 times the wheel-hop period / 2 pi
  fine.hold_step = 1e-4;
  SimulationSummary sc, sf;
  const auto a = Simulated(*model, input, 3.0, 20.0, coarse, &sc);
  const auto b = Simulated(*model, input, 3.0, 20.0, fine, &sf);
  EXPECT_EQ(sc.substeps, 1);
  EXPECT_EQ(sf.substeps, 500);
  for (size_t k = 0; k < a.size(); ++k) {
    double peak = 0.0;
    for (double v : b[k]) peak = std::max(peak, std::abs(v));
    ASSERT_GT(peak, 0.0);
    for (size_t i = 0; i < a[k].size(); ++i) {
      // Only rounding separates them: 500 times as many products on one side.
      EXPECT_NEAR(a[k][i], b[k][i], 1e-10 * peak) << "output " << k << " sample " << i;
    }
  }
}

TEST(ExactSteps, MatchTheClosedFormSteadyStateOfTheQuarterCarOnASineRoad) {
  constexpr double kAmplitude = 0.01, kOmega = 2.0 * 3.141592653589793 * 9.0;
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  testing::TestSine road(kAmplitude, kOmega);
  SimulationSummary summary;
  const auto r = Simulated(*model, road, 12.0, 1000.0, {}, &summary);
  EXPECT_EQ(summary.method, Method::kExact);
  // From 8 s on the start-up transient (slowest decay about 3.8 / s) is below 1e-13 m.
  double worst = 0.0;
  for (size_t i = 8000; i < r[0].size(); ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    const double expected = testing::QuarterCarSteadyBody(kAmplitude, kOmega, t);
    worst = std::max(worst, std::abs(r[0][i] - expected));
  }
  // The cubic hold of a 9 Hz sine at 0.5 ms: (w h)^4 / 384 = 2e-9 relative.
  EXPECT_LT(worst, 1e-8 * testing::QuarterCarSteadyBodyAmplitude(kAmplitude, kOmega))
      << "worst " << worst;
}

TEST(ExactSteps, AreUsedOnlyForLinearMemorylessModels) {
  std::unique_ptr<DynamicModel> linear = BuildModel(testing::Spec("quarter_car"));
  EXPECT_TRUE(IsLinearModel(*linear));
  ModelSpec stop = testing::Spec("quarter_car");
  stop.connections = {{"suspension", false, {{"bump_stop", "stop", {}}}}};
  EXPECT_FALSE(IsLinearModel(*BuildModel(stop)));
  // The top mount's series damper carries an internal state.
  EXPECT_FALSE(IsLinearModel(*BuildModel(testing::Spec("quarter_car_top_mount"))));
  // Linearity is the type's, not the values': a cubic spring with its higher terms at zero
  // still runs under RK4, so that a fit of k3 from 0 sees no jump between methods.
  ModelSpec cubic = testing::Spec("quarter_car");
  cubic.connections = {{"suspension",
                        false,
                        {{"polynomial_spring", "extra", {{"k1", 1e3}, {"k2", 0.0}, {"k3", 0.0}}}}}};
  EXPECT_FALSE(IsLinearModel(*BuildModel(cubic)));

  // A stop of exponent 1 is piecewise linear (piecewise_step.h); a progressive one is neither.
  EXPECT_EQ(PlanSteps(*BuildModel(stop), 1.0, 100.0, {}).method, Method::kExact);
  ModelSpec progressive = testing::Spec("quarter_car");
  progressive.connections = {{"suspension", false, {{"bump_stop", "stop", {{"exponent", 2.0}}}}}};
  SolverOptions exact;
  exact.method = Method::kExact;
  const ChannelDrive none{};
  const int outputs[] = {0};
  std::vector<std::vector<double>> r;
  SimulationSummary s =
      Simulate(*BuildModel(progressive), {&none, 1}, 1.0, 100.0, outputs, &r, exact);
  EXPECT_EQ(s.termination, SimulationSummary::Termination::kUnsupported);
  EXPECT_NE(s.message.find("piecewise-linear model"), std::string::npos) << s.message;
  EXPECT_EQ(PlanSteps(*BuildModel(progressive), 1.0, 100.0, {}).method, Method::kRungeKutta4);
}

// One mass on a spring and a damper to ground, no input channel at all: each step from
// (q, q') = (1, 0) must land on the closed-form damped cosine, whatever its length.
class Oscillator final : public DynamicModel {
 public:
  Oscillator() : DynamicModel({"q"}, Eigen::MatrixXd::Constant(1, 1, 2.0), {}, Springs(), 0) {}
  void Outputs(const Snapshot&, double*) const override {}

 private:
  static std::vector<ModelConnection> Springs() {
    std::vector<ModelConnection> c;
    c.push_back({Connection("mount"), {1.0}, {}});
    c[0].forces.Add(std::make_unique<LinearSpring>(50.0));
    c[0].forces.Add(std::make_unique<LinearDamper>(4.0));
    return c;
  }
};

TEST(ExactSteps, TakeAModelWithoutInputsAlongItsClosedFormFreeDecay) {
  // m = 2, k = 50, c = 4: zeta w = 1, wd = sqrt(25 - 1).
  const Oscillator model;
  ASSERT_TRUE(IsLinearModel(model));
  const double wd = std::sqrt(24.0);
  for (double h : {1e-3, 0.1, 0.7}) {
    LinearStepper stepper(model, h);
    double z[2] = {1.0, 0.0};
    stepper.Step(nullptr, nullptr, nullptr, nullptr, z);
    const double q = std::exp(-h) * (std::cos(wd * h) + std::sin(wd * h) / wd);
    const double qd = -std::exp(-h) * (wd + 1.0 / wd) * std::sin(wd * h);
    EXPECT_NEAR(z[0], q, 1e-13) << h;
    EXPECT_NEAR(z[1], qd, 1e-12) << h;
  }
}

TEST(ExactSteps, GiveWayToRungeKuttaWhenTheyWouldCostMore) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  SolverOptions options;
  EXPECT_EQ(PlanSteps(*model, 10.0, 1000.0, options).method, Method::kExact);
  EXPECT_EQ(PlanSteps(*model, 10.0, 1000.0, options).substeps, 2.0);  // 1 ms / 0.5 ms
  options.hold_step = 1e-6;  // 100 dense 4x8 products per RK4 step of 1e-4 s
  EXPECT_EQ(PlanSteps(*model, 10.0, 1000.0, options).method, Method::kRungeKutta4);
  options.method = Method::kExact;
  EXPECT_EQ(PlanSteps(*model, 10.0, 1000.0, options).method, Method::kExact);
  // The choice rests on the structure alone: a stiff light wheel, whose RK4 step is 30 times
  // shorter, changes nothing, so every candidate of a plan runs under one method.
  options = {};
  options.hold_step = 1e-6;
  std::unique_ptr<DynamicModel> stiff =
      BuildModel(testing::Spec("quarter_car"), {{"kt", 1e8}, {"mu", 0.1}, {"ct", 0.0}});
  EXPECT_EQ(PlanSteps(*stiff, 10.0, 1000.0, options).method, Method::kRungeKutta4);
}

}  // namespace
}  // namespace sprung::sim
