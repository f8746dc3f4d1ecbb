// The quarter car through the solver against closed-form results of its linear equations
//   ms xb'' = -ks (xb - xw) - cs (xb' - xw')
//   mu xw'' =  ks (xb - xw) + cs (xb' - xw') - kt (xw - zr) - ct (xw' - zr')
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "unsupported/Eigen/MatrixFunctions"
#include "worker/sim/models/topology.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Complex = std::complex<double>;
using testing::BuildModel;

// Ref. 004 defaults.
constexpr double kMs = 395.0, kMu = 38.0, kKs = 29300.0, kCs = 3000.0, kKt = 290000.0, kCt = 3100.0;

int Output(const char* name) { return testing::OutputIndex("quarter_car", name); }

// Body displacement / road displacement at angular frequency w, from the 2x2 complex system.
Complex BodyTransfer(double w) {
  const Complex j(0.0, 1.0);
  const Complex susp = kKs + j * w * kCs;
  const Complex tyre = kKt + j * w * kCt;
  const Complex a11 = -kMs * w * w + susp, a12 = -susp;
  const Complex a21 = -susp, a22 = -kMu * w * w + susp + tyre;
  // [a11 a12; a21 a22] [Xb; Xw] = [0; tyre]  =>  Xb = -a12 tyre / det.
  return -a12 * tyre / (a11 * a22 - a12 * a21);
}

// Amplitude and phase of the w-component of y, from a projection over whole periods.
Complex Fourier(const std::vector<double>& y, double fs, double w, std::size_t first) {
  double s = 0.0, c = 0.0;
  for (std::size_t k = first; k < y.size(); ++k) {
    const double t = static_cast<double>(k) / fs;
    s += y[k] * std::sin(w * t);
    c += y[k] * std::cos(w * t);
  }
  const double n = static_cast<double>(y.size() - first);
  // y = A sin(wt + p) = A cos p sin wt + A sin p cos wt.
  return Complex(2.0 * s / n, 2.0 * c / n);
}

TEST(QuarterCar, SteadyStateSineMatchesAnalyticTransferFunctionWithinHalfPercent) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  const int body = Output("body_disp");
  double worst = 0.0;
  for (double f : {0.5, 1.0, 1.3, 2.0, 5.0, 10.0, 14.6, 20.0, 30.0}) {
    const double w = 2.0 * std::numbers::pi * f;
    testing::TestSine road(0.01, w);
    const ChannelDrive drive{&road, 0.0};
    // 100 samples per period; 12 s lets the slowest transient (time constant about 0.3 s)
    // die out; the projection uses the last whole periods within about 4 s.
    const double fs = 100.0 * f;
    std::vector<std::vector<double>> records;
    const int outputs[] = {body};
    SimulationSummary summary = Simulate(*model, {&drive, 1}, 12.0, fs, outputs, &records);
    ASSERT_TRUE(summary.ok()) << summary.message;
    const std::size_t window = 100 * static_cast<std::size_t>(std::max(1.0, std::floor(4.0 * f)));
    const Complex measured = Fourier(records[0], fs, w, records[0].size() - window) / 0.01;
    const Complex expected = BodyTransfer(w);
    const double error = std::abs(std::abs(measured) / std::abs(expected) - 1.0);
    worst = std::max(worst, error);
    EXPECT_LT(error, 0.005) << "at " << f << " Hz: |H| " << std::abs(measured) << " vs "
                            << std::abs(expected);
    EXPECT_NEAR(std::arg(measured / expected), 0.0, 0.005) << "phase at " << f << " Hz";
  }
  // RK4 at 1e-4 s is far better than the contract; a regression in the solver shows here.
  EXPECT_LT(worst, 1e-6);
  std::printf("worst relative |H| error: %.3g\n", worst);
}

TEST(QuarterCar, StepResponseMatchesMatrixExponentialSolutionAndSettlesToStepHeight) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  constexpr double kHeight = 0.05;  // ref. 004: 50 mm
  testing::TestStep road(kHeight);
  const ChannelDrive drive{&road, 0.0};
  const int outputs[] = {Output("body_disp"), Output("wheel_disp"), Output("susp_travel"),
                         Output("tyre_deflection"), Output("body_acc")};
  std::vector<std::vector<double>> r;
  SimulationSummary summary = Simulate(*model, {&drive, 1}, 10.0, 200.0, outputs, &r);
  ASSERT_TRUE(summary.ok()) << summary.message;
  ASSERT_EQ(r[0].size(), 2000u);

  // For t >= 0 the road is constant, so z = (xb, xw, xb', xw') obeys z' = A (z - z_ss) with
  // z_ss = (h, h, 0, 0): z(t) = z_ss + exp(A t) (z0 - z_ss).
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 2) = a(1, 3) = 1.0;
  a(2, 0) = -kKs / kMs, a(2, 1) = kKs / kMs, a(2, 2) = -kCs / kMs, a(2, 3) = kCs / kMs;
  a(3, 0) = kKs / kMu, a(3, 1) = -(kKs + kKt) / kMu;
  a(3, 2) = kCs / kMu, a(3, 3) = -(kCs + kCt) / kMu;
  const Eigen::Vector4d z_ss(kHeight, kHeight, 0.0, 0.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < r[0].size(); k += 7) {
    const double t = static_cast<double>(k) / 200.0;
    const Eigen::Vector4d z = z_ss + (a * t).exp() * (-z_ss);
    worst = std::max({worst, std::abs(r[0][k] - z(0)), std::abs(r[1][k] - z(1))});
  }
  EXPECT_LT(worst, 1e-9) << "worst displacement error (m)";
  std::printf("worst step-response displacement error: %.3g m\n", worst);
  EXPECT_NEAR(r[0].back(), kHeight, 1e-7);
  EXPECT_NEAR(r[1].back(), kHeight, 1e-7);
  EXPECT_NEAR(r[2].back(), 0.0, 1e-7);
  EXPECT_NEAR(r[3].back(), 0.0, 1e-7);
  EXPECT_NEAR(r[4].back(), 0.0, 1e-5);
}

TEST(QuarterCar, FirstSampleIsStaticEquilibriumAtZeroInput) {
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  const ChannelDrive none{};
  const int outputs[] = {Output("body_disp"), Output("wheel_acc"), Output("tyre_force")};
  std::vector<std::vector<double>> r;
  ASSERT_TRUE(Simulate(*model, {&none, 1}, 1.0, 100.0, outputs, &r).ok());
  for (const std::vector<double>& series : r) {
    for (double v : series) EXPECT_EQ(v, 0.0);
  }
}

TEST(QuarterCar, TyreForceIsKtTimesCompressionInTheStaticLimit) {
  // After a 50 mm step the tyre returns to its static load: the dynamic force decays to 0,
  // while the suspension force has to carry ks times the (zero) travel. At the instant of the
  // step the wheel has not moved, so the tyre force jumps to kt * h.
  std::unique_ptr<DynamicModel> model = BuildModel(testing::Spec("quarter_car"));
  testing::TestStep road(0.05);
  const ChannelDrive drive{&road, 0.0};
  const int outputs[] = {Output("tyre_force")};
  std::vector<std::vector<double>> r;
  ASSERT_TRUE(Simulate(*model, {&drive, 1}, 5.0, 1000.0, outputs, &r).ok());
  EXPECT_DOUBLE_EQ(r[0][0], kKt * 0.05);
  EXPECT_NEAR(r[0].back(), 0.0, 1e-3);
}

}  // namespace
}  // namespace sprung::sim
