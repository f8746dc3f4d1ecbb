#include "worker/sim/solver/solver.h"

#include <cmath>
#include <numbers>

#include "gtest/gtest.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using testing::BuildModel;

TEST(NumSamples, IsFloorOfDurationTimesRateAtLeastOne) {
  EXPECT_EQ(NumSamples(10.0, 100.0), 1000);
  EXPECT_EQ(NumSamples(0.3, 10.0), 3);  // 0.3 * 10 is 2.9999999999999996 in binary
  EXPECT_EQ(NumSamples(0.001, 10.0), 1);
}

TEST(MaxStableStep, IsTheMaxStepForTheSeedQuarterCar) {
  // Fastest seed-004 mode: wheel hop near 92 rad/s, a twentieth of its period is 3.4 ms.
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  EXPECT_DOUBLE_EQ(MaxStableStep(*model, {}), 1e-4);
}

TEST(MaxStableStep, IsATwentiethOfTheFastestPeriodForAStiffLightWheel) {
  // kt = 1e8 N/m on mu = 0.1 kg: about 3.2e4 rad/s, period 2e-4 s, so h about 1e-5 s.
  std::unique_ptr<DynamicModel> model =
      BuildModel(testing::Spec("quarter_car"), {{"kt", 1e8}, {"mu", 0.1}, {"ct", 0.0}});
  const double h = MaxStableStep(*model, {});
  const double omega = std::sqrt((1e8 + 29300.0) / 0.1);  // wheel on both springs
  EXPECT_NEAR(h, 2.0 * std::numbers::pi / (20.0 * omega), 2e-3 * h);
}

TEST(Simulate, SubstepsDivideTheOutputIntervalExactly) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  const ChannelDrive none{};
  const int outputs[] = {0};
  std::vector<std::vector<double>> r;
  // RK4 at max_step, ceil((1/300) / 1e-4) = 34; the linear quarter car's default, exact steps
  // at the hold step, ceil((1/300) / 5e-4) = 7.
  const struct {
    SolverOptions::Method asked, used;
    int substeps;
  } cases[] = {{SolverOptions::Method::kRungeKutta4, SolverOptions::Method::kRungeKutta4, 34},
               {SolverOptions::Method::kAuto, SolverOptions::Method::kExact, 7}};
  for (const auto& c : cases) {
    SolverOptions options;
    options.method = c.asked;
    SimulationSummary s = Simulate(*model, {&none, 1}, 1.0, 300.0, outputs, &r, options);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.method, c.used);
    EXPECT_EQ(s.substeps, c.substeps);
    EXPECT_DOUBLE_EQ(s.step * s.substeps, 1.0 / 300.0);
    EXPECT_EQ(s.steps, c.substeps * 299);
    EXPECT_EQ(r[0].size(), 300u);
  }
}

TEST(Simulate, IsBitIdenticalWhenRepeated) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  testing::TestSine road(0.02, 9.0);
  const ChannelDrive drive{&road, 0.0};
  const int outputs[] = {2, 5};
  std::vector<std::vector<double>> a, b;
  ASSERT_TRUE(Simulate(*model, {&drive, 1}, 2.0, 500.0, outputs, &a).ok());
  ASSERT_TRUE(Simulate(*model, {&drive, 1}, 2.0, 500.0, outputs, &b).ok());
  EXPECT_EQ(a, b);
}

TEST(Simulate, NegativeStiffnessMakingTheCarStaticallyUnstableIsReportedAsDivergence) {
  // A -100 kN/m spring in parallel with ks = 29.3 kN/m, in series with the tyre: the body
  // sits on about -93.5 kN/m net and any disturbance grows like exp(15 t).
  ModelSpec spec = testing::Spec("quarter_car");
  spec.connections = {{"suspension", false, {{"linear_spring", "qzs", {{"k", -1e5}}}}}};
  std::unique_ptr<DynamicModel> model = BuildModel(spec);
  testing::TestStep road(0.05);
  const ChannelDrive drive{&road, 0.0};
  const int outputs[] = {0};
  std::vector<std::vector<double>> r;
  SimulationSummary s = Simulate(*model, {&drive, 1}, 10.0, 100.0, outputs, &r);
  ASSERT_EQ(s.termination, SimulationSummary::Termination::kDiverged);
  // |q| reaches 1000 m from about 0.05 m at a rate of ~15/s: ln(2e4)/15 is about 0.66 s.
  EXPECT_GT(s.failure_time, 0.3);
  EXPECT_LT(s.failure_time, 2.0);
  EXPECT_NE(s.message.find("diverged at t = "), std::string::npos) << s.message;
  EXPECT_LT(r[0].size(), 1000u);
}

TEST(Simulate, TooManyStepsIsRefusedBeforeAnyWork) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  const ChannelDrive none{};
  const int outputs[] = {0};
  std::vector<std::vector<double>> r;
  SolverOptions options;
  options.max_steps = 1000;
  SimulationSummary s = Simulate(*model, {&none, 1}, 1.0, 100.0, outputs, &r, options);
  EXPECT_EQ(s.termination, SimulationSummary::Termination::kTooManySteps);
  EXPECT_EQ(s.steps, 0);
}

TEST(Simulate, AnRk4StepBelowMinStepIsRefusedBeforeAnyWork) {
  // The stiff light wheel above needs steps of about 1e-5 s (its mode, closed form).
  std::unique_ptr<DynamicModel> model =
      BuildModel(testing::Spec("quarter_car"), {{"kt", 1e8}, {"mu", 0.1}, {"ct", 0.0}});
  const double h = MaxStableStep(*model, {});
  const ChannelDrive none{};
  const int outputs[] = {0};
  std::vector<std::vector<double>> r;
  SolverOptions options;
  options.method = SolverOptions::Method::kRungeKutta4;
  options.min_step = 2 * h;
  SimulationSummary refused = Simulate(*model, {&none, 1}, 0.1, 100.0, outputs, &r, options);
  EXPECT_EQ(refused.termination, SimulationSummary::Termination::kTooManySteps);
  EXPECT_EQ(refused.steps, 0);
  EXPECT_NE(refused.message.find("below solver.min_step"), std::string::npos) << refused.message;
  // A floor below the step it needs changes nothing.
  options.min_step = h / 2;
  SimulationSummary run = Simulate(*model, {&none, 1}, 0.1, 100.0, outputs, &r, options);
  EXPECT_EQ(run.termination, SimulationSummary::Termination::kCompleted) << run.message;
  EXPECT_GT(run.steps, 0);
}

TEST(Simulate, ChannelDelayShiftsTheInputInTime) {
  // Half car with only the rear driven, delayed by 0.5 s: nothing moves before 0.5 s.
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("half_car"));
  testing::TestStep road(0.05);
  const ChannelDrive drives[] = {{nullptr, 0.0}, {&road, 0.5}};
  const int outputs[] = {15, 11};  // rear_road, rear_travel
  for (const auto method : {SolverOptions::Method::kRungeKutta4, SolverOptions::Method::kExact}) {
    SCOPED_TRACE(method == SolverOptions::Method::kExact ? "exact" : "rk4");
    SolverOptions options;
    options.method = method;
    std::vector<std::vector<double>> r;
    ASSERT_TRUE(Simulate(*model, drives, 2.0, 100.0, outputs, &r, options).ok());
    for (int k = 0; k < 50; ++k) {
      EXPECT_EQ(r[0][k], 0.0) << k;
      EXPECT_EQ(r[1][k], 0.0) << k;
    }
    EXPECT_EQ(r[0][50], 0.05);
    // Body still, road up 50 mm: compression. RK4 sees the jump only in its last stage; the
    // exact method holds it as a cubic over the last 0.5 ms step, in which the wheel starts
    // to follow (by 53 um).
    EXPECT_NEAR(r[1][50], -0.05, method == SolverOptions::Method::kExact ? 1e-4 : 1e-12);
  }
}

}  // namespace
}  // namespace sprung::sim
