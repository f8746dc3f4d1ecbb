// The error-controlled method (adaptive_step.h) against what is known exactly: the quarter
// car's closed-form sine response, a mass's closed-form step response read between steps
// from the dense output, a bump-stop contact against a fine fixed-step reference, and the
// stiffness and step-count limits.
#include "worker/sim/solver/adaptive_step.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Method = SolverOptions::Method;
using testing::BuildModel;

constexpr double kPi = 3.141592653589793;

SimulationSummary Simulated(const DynamicModel& model, const Excitation* input, double duration,
                            double rate, const std::vector<int>& outputs,
                            const SolverOptions& options,
                      std::vector<std::vector<double>>* r) {
  std::vector<ChannelDrive> drives(model.num_inputs(), ChannelDrive{input, 0.0});
  return Simulate(model, drives, duration, rate, outputs, r, options);
}

SolverOptions Adaptive(double rtol = 1e-8, double atol = 1e-10) {
  SolverOptions o;
  o.method = Method::kAdaptive;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

// Worst |record - expected(t)| from sample `from` on.
template <typename F>
double WorstError(const std::vector<double>& record, double rate, size_t from, F expected) {
  double worst = 0.0;
  for (size_t i = from; i < record.size(); ++i) {
    worst = std::max(worst, std::abs(record[i] - expected(static_cast<double>(i) / rate)));
  }
  return worst;
}

TEST(AdaptiveSteps, MatchTheClosedFormSteadyStateOfTheQuarterCarOnASineRoad) {
  constexpr double kAmplitude = 0.01, kOmega = 2.0 * kPi * 9.0;
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  testing::TestSine road(kAmplitude, kOmega);
  const std::vector<int> body = {testing::OutputIndex("quarter_car", "body_disp")};
  const double scale = testing::QuarterCarSteadyBodyAmplitude(kAmplitude, kOmega);
  auto expected = [&](double t) { return testing::QuarterCarSteadyBody(kAmplitude, kOmega, t); };
  // Tighter tolerances buy a smaller error: the controller is doing its work.
  double previous = 1.0;
  for (double rtol : {1e-3, 1e-5, 1e-7, 1e-9}) {
    std::vector<std::vector<double>> r;
    // Samples at 100 Hz and no bound on the step but the controller's.
    SolverOptions options = Adaptive(rtol, rtol * 1e-2);
    options.adaptive_max_step = 1.0;
    SimulationSummary s = Simulated(*model, &road, 12.0, 100.0, body, options, &r);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.method, Method::kAdaptive);
    // From 8 s on the start-up transient (slowest decay about 3.8 / s) is below 1e-13 m.
    const double error = WorstError(r[0], 100.0, 800, expected) / scale;
    std::cout << "rtol " << rtol << ": worst relative error " << error << ", " << s.steps
              << " steps, " << s.rejected_steps << " rejected\n";
    EXPECT_LT(error, previous) << "rtol " << rtol;
    EXPECT_LT(error, 2.0 * rtol) << "rtol " << rtol;
    previous = error;
  }
}

// One mass on a spring and a damper to an input channel; outputs its displacement.
class BaseExcitedMass final : public DynamicModel {
 public:
  BaseExcitedMass() : DynamicModel({"q"}, Eigen::MatrixXd::Constant(1, 1, 2.0), {{"base"}},
                                   Mounts(), 1) {}
  void Outputs(const Snapshot& s, double* out) const override { out[0] = s.q[0]; }

 private:
  static std::vector<ModelConnection> Mounts() {
    std::vector<ModelConnection> c;
    c.push_back({Connection("mount"), {1.0}, {-1.0}});
    c[0].forces.Add(std::make_unique<LinearSpring>(50.0));
    c[0].forces.Add(std::make_unique<LinearDamper>(4.0));
    return c;
  }
};

TEST(AdaptiveSteps, ReadTheClosedFormStepResponseBetweenStepsFromTheDenseOutput) {
  // m = 2, k = 50, c = 4 on a base that jumps by H at t = 0 without a velocity impulse:
  // q = H (1 - e^-t (cos wd t + sin wd t / wd)), zeta w = 1, wd = sqrt(24).
  const BaseExcitedMass model;
  testing::TestStep base(0.02);
  const double wd = std::sqrt(24.0);
  auto expected = [&](double t) {
    return 0.02 * (1.0 - std::exp(-t) * (std::cos(wd * t) + std::sin(wd * t) / wd));
  };
  // 10 kHz samples under a loose tolerance: many samples per step, all from the interpolant.
  SolverOptions loose = Adaptive(1e-6, 1e-9);
  loose.adaptive_max_step = 0.05;
  std::vector<std::vector<double>> r;
  SimulationSummary s = Simulated(model, &base, 4.0, 10000.0, {0}, loose, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(r[0].size(), 40000u);
  EXPECT_LT(s.steps, 4000) << "the test needs steps longer than the sample interval";
  EXPECT_LT(WorstError(r[0], 10000.0, 0, expected), 2e-6 * 0.02);
}

TEST(AdaptiveSteps, CrossAnInputJumpByShrinkingOntoIt) {
  // The same mass, its base jumping at t = 0.5 s: the step straddling the jump is cut down
  // until it meets the tolerance, and the response is the closed form shifted by 0.5 s.
  const BaseExcitedMass model;
  testing::TestStep base(0.02);
  const double wd = std::sqrt(24.0);
  auto expected = [&](double t) {
    if (t < 0.5) return 0.0;
    t -= 0.5;
    return 0.02 * (1.0 - std::exp(-t) * (std::cos(wd * t) + std::sin(wd * t) / wd));
  };
  const ChannelDrive delayed{&base, 0.5};
  std::vector<std::vector<double>> r;
  const int output = 0;
  SimulationSummary s =
      Simulate(model, {&delayed, 1}, 3.0, 1000.0, {&output, 1}, &r, Adaptive());
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_GT(s.rejected_steps, 0);
  EXPECT_LT(s.smallest_step, 1e-6);
  EXPECT_LT(WorstError(r[0], 1000.0, 0, expected), 1e-6 * 0.02);
}

TEST(AdaptiveSteps, ResolveABumpStopContactByStepControlAsAFineRungeKuttaReferenceDoes) {
  // A 5 cm, 2 Hz road drives the suspension through its 2 cm compression clearance into a
  // 1e6 N/m stop: a kink in the force at every contact.
  std::unique_ptr<DynamicModel> model = testing::QuarterCarWithStop(1e6);
  testing::TestSine road(0.05, 2.0 * kPi * 2.0);
  const std::vector<int> outputs = {testing::OutputIndex("quarter_car", "body_acc"),
                                    testing::OutputIndex("quarter_car", "susp_travel")};
  SolverOptions reference;
  reference.method = Method::kRungeKutta4;
  reference.max_step = 2e-6;
  std::vector<std::vector<double>> a, b;
  ASSERT_TRUE(Simulated(*model, &road, 3.0, 500.0, outputs, reference, &b).ok());
  const SimulationSummary s = Simulated(*model, &road, 3.0, 500.0, outputs, Adaptive(), &a);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(s.method, Method::kAdaptive);
  EXPECT_GT(s.rejected_steps, 0) << "the contacts should cost rejected steps";
  const double travel_min = *std::min_element(b[1].begin(), b[1].end());
  ASSERT_LT(travel_min, -0.021) << "the stop must engage";
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_LT(testing::WorstRelative(a[k], b[k]), 1e-6) << "output " << k;
  }
}

TEST(AdaptiveSteps, GiveBitIdenticalSamplesOnEveryRun) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car_top_mount"));
  testing::TestSine road(0.01, 2.0 * kPi * 7.0);
  const std::vector<int> outputs = {0, 1, 2};
  std::vector<std::vector<double>> a, b;
  ASSERT_TRUE(Simulated(*model, &road, 2.0, 500.0, outputs, Adaptive(), &a).ok());
  ASSERT_TRUE(Simulated(*model, &road, 2.0, 500.0, outputs, Adaptive(), &b).ok());
  EXPECT_EQ(a, b);
}

TEST(AdaptiveSteps, ReportAStiffElementAndStopAtTheStepLimit) {
  // A Maxwell element of kd = 1e8 N/m through a 10 N s/m damper relaxes at 1e7 / s: stability,
  // not accuracy, holds the explicit step near 3.3e-7 s.
  ModelSpec spec = testing::Spec("quarter_car");
  spec.connections = {
      {"suspension", false, {{"maxwell", "mount", {{"kd", 1e8}, {"c", 10.0}}}}}};
  std::unique_ptr<DynamicModel> model = BuildModel(spec);
  testing::TestSine road(0.01, 2.0 * kPi * 5.0);
  std::vector<std::vector<double>> r;
  SimulationSummary s = Simulated(*model, &road, 0.05, 1000.0, {0}, Adaptive(), &r);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_TRUE(s.stiff);
  EXPECT_LT(s.smallest_step, 1e-6);

  std::unique_ptr<DynamicModel> soft = BuildModel(testing::Spec("quarter_car_top_mount"));
  s = Simulated(*soft, &road, 0.5, 1000.0, {0}, Adaptive(), &r);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_FALSE(s.stiff);

  // Without the hand-over to implicit steps (implicit_step_test.cc) it crawls into the limit.
  SolverOptions limited = Adaptive();
  limited.implicit_when_stiff = false;
  limited.max_steps = 1000;
  s = Simulated(*model, &road, 0.05, 1000.0, {0}, limited, &r);
  EXPECT_EQ(s.termination, SimulationSummary::Termination::kTooManySteps);
  EXPECT_NE(s.message.find("more than 1000 steps"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace sprung::sim
