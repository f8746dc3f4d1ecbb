// The linearly implicit method (implicit_step.h) against what is known: the quarter car's
// closed-form sine response, a stiff Maxwell mount (a 1e7 / s relaxation) against a fine
// fixed-step reference at a hundredth of the steps explicit methods need (steps of about
// 1e-4 s, h lambda near 1000: what L-stability is for), the adaptive method's hand-over once it
// finds the model stiff and back when it is soft, and bump-stop contacts.
#include "worker/sim/solver/implicit_step.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Method = SolverOptions::Method;
using testing::BuildModel;
using testing::WorstRelative;

constexpr double kPi = 3.141592653589793;

SimulationSummary Simulated(const DynamicModel& model, const Excitation* input, double duration,
                            double rate, const std::vector<int>& outputs,
                            const SolverOptions& options, std::vector<std::vector<double>>* r) {
  std::vector<ChannelDrive> drives(model.num_inputs(), ChannelDrive{input, 0.0});
  return Simulate(model, drives, duration, rate, outputs, r, options);
}

SolverOptions With(Method method, double rtol, double atol) {
  SolverOptions o;
  o.method = method;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

TEST(ImplicitSteps, MatchTheClosedFormSteadyStateOfTheQuarterCarOnASineRoad) {
  constexpr double kAmplitude = 0.01, kOmega = 2.0 * kPi * 9.0;
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  testing::TestSine road(kAmplitude, kOmega);
  const std::vector<int> body = {testing::OutputIndex("quarter_car", "body_disp")};
  const double scale = testing::QuarterCarSteadyBodyAmplitude(kAmplitude, kOmega);
  double previous = 1.0;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    std::vector<std::vector<double>> r;
    const SimulationSummary s =
        Simulated(*model, &road, 12.0, 100.0, body, With(Method::kImplicit, rtol, rtol * 1e-2), &r);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.method, Method::kImplicit);
    EXPECT_EQ(s.implicit_steps, s.steps);
    double worst = 0.0;  // from 8 s on, past the start-up transient
    for (size_t i = 800; i < r[0].size(); ++i) {
      const double t = static_cast<double>(i) / 100.0;
      const double expected = testing::QuarterCarSteadyBody(kAmplitude, kOmega, t);
      worst = std::max(worst, std::abs(r[0][i] - expected));
    }
    const double error = worst / scale;
    std::cout << "rtol " << rtol << ": worst relative error " << error << ", " << s.steps
              << " steps, " << s.rejected_steps << " rejected\n";
    EXPECT_LT(error, previous) << "rtol " << rtol;
    EXPECT_LT(error, 20.0 * rtol) << "rtol " << rtol;
    previous = error;
  }
}

// The quarter car whose suspension carries a Maxwell element of kd = 1e8 N/m through a 10 N s/m
// damper: it relaxes at kd / c = 1e7 / s, so an explicit step must stay near 3e-7 s.
std::unique_ptr<DynamicModel> StiffMaxwellCar() {
  ModelSpec spec = testing::Spec("quarter_car");
  spec.connections = {{"suspension", false, {{"maxwell", "mount", {{"kd", 1e8}, {"c", 10.0}}}}}};
  return BuildModel(spec);
}

TEST(ImplicitSteps, FollowAStiffMaxwellMountWithAHundredthOfTheExplicitStepsWithin1e6) {
  std::unique_ptr<DynamicModel> model = StiffMaxwellCar();
  testing::TestSine road(0.01, 2.0 * kPi * 5.0);
  const std::vector<int> outputs = {testing::OutputIndex("quarter_car", "body_acc"),
                                    testing::OutputIndex("quarter_car", "susp_travel")};
  SolverOptions reference;
  reference.method = Method::kRungeKutta4;
  reference.max_step = 5e-8;  // a sixth of the stability limit; RK4's error is far below 1e-9
  std::vector<std::vector<double>> expected, got, explicit_steps;
  ASSERT_TRUE(Simulated(*model, &road, 0.1, 1000.0, outputs, reference, &expected).ok());
  const SimulationSummary s =
      Simulated(*model, &road, 0.1, 1000.0, outputs, With(Method::kImplicit, 1e-8, 1e-12), &got);
  ASSERT_TRUE(s.ok()) << s.message;
  SolverOptions dopri = With(Method::kAdaptive, 1e-8, 1e-12);
  dopri.implicit_when_stiff = false;
  const SimulationSummary d =
      Simulated(*model, &road, 0.1, 1000.0, outputs, dopri, &explicit_steps);
  ASSERT_TRUE(d.ok()) << d.message;
  std::cout << "implicit " << s.steps << " steps (" << s.rejected_steps
            << " rejected), explicit " << d.steps << "\n";
  EXPECT_LT(s.steps * 100, d.steps);
  for (size_t k = 0; k < outputs.size(); ++k) {
    EXPECT_LT(WorstRelative(got[k], expected[k]), 1e-6) << "output " << k;
  }
}

TEST(ImplicitSteps, TakeOverFromTheAdaptiveMethodOnceItFindsTheModelStiff) {
  std::unique_ptr<DynamicModel> model = StiffMaxwellCar();
  testing::TestSine road(0.01, 2.0 * kPi * 5.0);
  const std::vector<int> outputs = {testing::OutputIndex("quarter_car", "body_acc")};
  std::vector<std::vector<double>> handed, implicit_only;
  const SimulationSummary s =
      Simulated(*model, &road, 0.1, 1000.0, outputs, With(Method::kAdaptive, 1e-8, 1e-12), &handed);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(s.method, Method::kAdaptive);
  EXPECT_TRUE(s.stiff);
  EXPECT_GT(s.implicit_steps, 0);
  EXPECT_LT(s.steps, 2000) << "the explicit steps before the hand-over, then few implicit ones";
  ASSERT_EQ(handed[0].size(), 100u);
  ASSERT_TRUE(Simulated(*model, &road, 0.1, 1000.0, outputs,
                        With(Method::kImplicit, 1e-8, 1e-12), &implicit_only)
                  .ok());
  EXPECT_LT(WorstRelative(handed[0], implicit_only[0]), 1e-6);
}

TEST(ImplicitSteps, ResolveABumpStopContactAsAFineRungeKuttaReferenceDoes) {
  // A 5 cm, 2 Hz road drives the suspension through its 2 cm clearance into a 1e8 N/m stop.
  std::unique_ptr<DynamicModel> model = testing::QuarterCarWithStop(1e8);
  testing::TestSine road(0.05, 2.0 * kPi * 2.0);
  const std::vector<int> outputs = {testing::OutputIndex("quarter_car", "body_acc"),
                                    testing::OutputIndex("quarter_car", "susp_travel")};
  SolverOptions reference;
  reference.method = Method::kRungeKutta4;
  reference.max_step = 1e-6;
  std::vector<std::vector<double>> expected, got;
  ASSERT_TRUE(Simulated(*model, &road, 1.5, 500.0, outputs, reference, &expected).ok());
  const double travel_min = *std::min_element(expected[1].begin(), expected[1].end());
  ASSERT_LT(travel_min, -0.0201) << "the stop must engage";
  const SimulationSummary s =
      Simulated(*model, &road, 1.5, 500.0, outputs, With(Method::kImplicit, 1e-9, 1e-13), &got);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_GT(s.rejected_steps, 0) << "the contacts should cost rejected steps";
  for (size_t k = 0; k < outputs.size(); ++k) {
    EXPECT_LT(WorstRelative(got[k], expected[k]), 1e-5) << "output " << k;
  }
}

// A Maxwell-like element whose internal deflection s relaxes towards x at 2e5 / s while the
// mount is pressed beyond 1 cm (x < -0.01) and at 1 / s otherwise; force 100 (x - s). Stiff
// while pressed, soft between.
class PressedRelaxation final : public ForceElement {
 public:
  int StateSize() const override { return 1; }
  void InitialState(double* state) const override { state[0] = 0.0; }
  double Force(double x, double, const double* state) const override {
    return 100.0 * (x - state[0]);
  }
  void StateDerivative(double x, double, const double* state, double* dstate) const override {
    dstate[0] = (x < -0.01 ? 2e5 : 1.0) * (x - state[0]);
  }
  Linearisation Linearise() const override { return {0.0, 0.0}; }
  double InternalRate() const override { return 2e5; }
};

// One mass (2 kg) on a spring (50 N/m), a damper (4 N s/m) and the element above to a base.
class PressedMount final : public DynamicModel {
 public:
  PressedMount()
      : DynamicModel({"q"}, Eigen::MatrixXd::Constant(1, 1, 2.0), {{"base"}}, Mounts(), 1) {}
  void Outputs(const Snapshot& s, double* out) const override { out[0] = s.q[0]; }

 private:
  static std::vector<ModelConnection> Mounts() {
    std::vector<ModelConnection> c;
    c.push_back({Connection("mount"), {1.0}, {-1.0}});
    c[0].forces.Add(std::make_unique<LinearSpring>(50.0));
    c[0].forces.Add(std::make_unique<LinearDamper>(4.0));
    c[0].forces.Add(std::make_unique<PressedRelaxation>());
    return c;
  }
};

TEST(ImplicitSteps, TakeOverWhileAMountIsStiffAndHandBackWhenItIsSoftAgain) {
  // A 10 cm, 1 Hz base motion presses the mount beyond 1 cm once a second: the adaptive run
  // hands over to implicit steps in each pressed phase (h lambda near 400 at 2 ms steps) and
  // back after it, and its samples are those of RK4 at its own stable step (1.6e-6 s).
  const PressedMount model;
  testing::TestSine base(0.1, 2.0 * kPi);
  std::vector<std::vector<double>> expected, got;
  SolverOptions reference;
  reference.method = Method::kRungeKutta4;
  ASSERT_TRUE(Simulated(model, &base, 2.0, 500.0, {0}, reference, &expected).ok());
  const SimulationSummary s =
      Simulated(model, &base, 2.0, 500.0, {0}, With(Method::kAdaptive, 1e-7, 1e-11), &got);
  ASSERT_TRUE(s.ok()) << s.message;
  std::cout << s.steps << " steps, " << s.implicit_steps << " of them implicit, "
            << s.rejected_steps << " rejected\n";
  EXPECT_TRUE(s.stiff);
  EXPECT_GT(s.implicit_steps, 0) << "no hand-over";
  EXPECT_LT(s.implicit_steps, s.steps) << "no hand-back";
  SolverOptions explicit_only = With(Method::kAdaptive, 1e-7, 1e-11);
  explicit_only.implicit_when_stiff = false;
  std::vector<std::vector<double>> crawled;
  const SimulationSummary d = Simulated(model, &base, 2.0, 500.0, {0}, explicit_only, &crawled);
  ASSERT_TRUE(d.ok()) << d.message;
  std::cout << "explicit only: " << d.steps << " steps\n";
  EXPECT_LT(s.steps * 5, d.steps);
  EXPECT_LT(WorstRelative(got[0], expected[0]), 1e-5);
}

TEST(ImplicitSteps, GiveBitIdenticalSamplesOnEveryRun) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car_top_mount"));
  testing::TestSine road(0.01, 2.0 * kPi * 7.0);
  const std::vector<int> outputs = {0, 1, 2};
  std::vector<std::vector<double>> a, b;
  const SolverOptions o = With(Method::kImplicit, 1e-7, 1e-11);
  ASSERT_TRUE(Simulated(*model, &road, 1.0, 500.0, outputs, o, &a).ok());
  ASSERT_TRUE(Simulated(*model, &road, 1.0, 500.0, outputs, o, &b).ok());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace sprung::sim
