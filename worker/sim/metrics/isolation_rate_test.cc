// Metric kind isolation_rate (ref. 002: eps = 1 - RMS_upper / RMS_lower across a mount) on
// records whose RMS is known exactly: sines over whole periods.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/metrics/iso2631.h"
#include "worker/sim/metrics/metric.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

std::vector<double> Sine(double seconds, double fs, double amplitude, double f) {
  std::vector<double> x(static_cast<std::size_t>(std::llround(seconds * fs)));
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = amplitude * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
  }
  return x;
}

MetricSpec Isolation(std::string weighting, double t_start = 0.0) {
  MetricSpec spec;
  spec.name = "eps";
  spec.kind = "isolation_rate";
  spec.output = "cab_acc, frame_acc";
  spec.weighting = std::move(weighting);
  spec.t_start = t_start;
  return spec;
}

absl::StatusOr<double> Compute(const MetricSpec& spec, const std::vector<double>& upper,
                               const std::vector<double>& lower, double fs) {
  const std::span<const double> records[] = {upper, lower};
  return ComputeMetric(spec, records, fs);
}

TEST(IsolationRate, OfTwoSinesIsOneMinusTheirAmplitudeRatio) {
  // Upper 0.42 m/s^2 at 3 Hz over lower 1.0 m/s^2 at 7 Hz, 10 s at 500 Hz: whole periods of
  // both, so each RMS is A / sqrt(2) to rounding and eps = 1 - 0.42 = 0.58.
  const double fs = 500.0;
  absl::StatusOr<double> eps =
      Compute(Isolation(""), Sine(10, fs, 0.42, 3.0), Sine(10, fs, 1.0, 7.0), fs);
  ASSERT_TRUE(eps.ok()) << eps.status();
  EXPECT_NEAR(*eps, 0.58, 1e-12);
  EXPECT_EQ(MetricOutputs(Isolation("")), (std::vector<std::string>{"cab_acc", "frame_acc"}));
}

TEST(IsolationRate, AnAmplifyingMountIsNegative) {
  const double fs = 500.0;
  absl::StatusOr<double> eps =
      Compute(Isolation(""), Sine(4, fs, 1.5, 2.0), Sine(4, fs, 1.0, 2.0), fs);
  ASSERT_TRUE(eps.ok()) << eps.status();
  EXPECT_NEAR(*eps, -0.5, 1e-12);
}

TEST(IsolationRate, WeightedUsesTheWeightingMagnitudeOfEachSide) {
  // Frequency-domain path at 200 Hz (exact gain): eps = 1 - A_u |Wk(f_u)| / (A_l |Wk(f_l)|),
  // read over [10, 20) s after the filter's start-up.
  const double fs = 200.0;
  absl::StatusOr<double> eps =
      Compute(Isolation("wk", 10.0), Sine(20, fs, 0.5, 8.0), Sine(20, fs, 1.0, 2.0), fs);
  ASSERT_TRUE(eps.ok()) << eps.status();
  const double expected = 1.0 - 0.5 * WeightingMagnitude(Weighting::kWk, 8.0) /
                                    WeightingMagnitude(Weighting::kWk, 2.0);
  EXPECT_NEAR(*eps, expected, 1e-4);
}

TEST(IsolationRate, BadSettingsAreRefusedNamingTheField) {
  MetricSpec one = Isolation("");
  one.output = "cab_acc";
  absl::Status status = ValidateMetric(one, 500.0, 10.0, "metrics[3]");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("metrics[3].output: isolation_rate needs two"));
  status = ValidateMetric(Isolation("wz"), 500.0, 10.0, "metrics[3]");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("metrics[3].weighting: unknown weighting"));
  // The one-record overload cannot serve a two-output kind.
  EXPECT_EQ(ComputeMetric(Isolation(""), Sine(1, 100, 1, 1), 100.0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(IsolationRate, AStillLowerSideIsAFailedPreconditionNotADivisionByZero) {
  const std::vector<double> still(1000, 0.0);
  absl::StatusOr<double> eps = Compute(Isolation(""), Sine(2, 500, 1, 3), still, 500.0);
  EXPECT_EQ(eps.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(eps.status().message()), HasSubstr("'frame_acc' is zero"));
}

}  // namespace
}  // namespace sprung::sim
