#include "worker/sim/metrics/weighting_filter.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kThirdOctaves[] = {0.5, 1, 2, 4, 6.3, 10, 20, 40, 63, 80};

std::vector<double> Sine(double seconds, double fs, double f) {
  std::vector<double> x(static_cast<std::size_t>(std::llround(seconds * fs)));
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
  }
  return x;
}

// Amplitude of a steady sine from the RMS of the last `seconds` (whole periods) of y.
double TailAmplitude(const std::vector<double>& y, double fs, double seconds) {
  const auto n = static_cast<std::size_t>(std::llround(seconds * fs));
  double sum = 0.0;
  for (std::size_t i = y.size() - n; i < y.size(); ++i) sum += y[i] * y[i];
  return std::sqrt(2.0 * sum / static_cast<double>(n));
}

TEST(WeightingFilter, IirGainIsWithinHalfAPercentOfAnalogUpTo80HzAtTheMinimumRate) {
  // Measured at fs = 2000 Hz: worst 0.35 % for Wk and Wd, both at 80 Hz.
  for (Weighting w : {Weighting::kWk, Weighting::kWd}) {
    absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(w, 2000.0);
    ASSERT_TRUE(filter.ok()) << filter.status();
    for (double f : kThirdOctaves) {
      EXPECT_NEAR(filter->Gain(f) / WeightingMagnitude(w, f), 1.0, 0.005)
          << WeightingName(w) << " at " << f << " Hz";
    }
  }
}

TEST(WeightingFilter, IirGainIsWithinThreeHundredthsOfAPercentOfAnalogAt8kHz) {
  // Measured: 0.022 % at 80 Hz; the bilinear error falls as 1 / fs^2.
  for (Weighting w : {Weighting::kWk, Weighting::kWd}) {
    absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(w, 8000.0);
    ASSERT_TRUE(filter.ok()) << filter.status();
    for (double f : kThirdOctaves) {
      EXPECT_NEAR(filter->Gain(f) / WeightingMagnitude(w, f), 1.0, 0.0003)
          << WeightingName(w) << " at " << f << " Hz";
    }
  }
}

TEST(WeightingFilter, WfIirGainIsWithinOnePercentOfAnalogUpToHalfAHertzAtTheMinimumRate) {
  // Measured at fs = 12.6 Hz: worst 0.63 % at 0.5 Hz. Wf falls steeply above f2 = 0.63 Hz,
  // so the same warping costs more relative gain there.
  absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(Weighting::kWf, 12.6);
  ASSERT_TRUE(filter.ok()) << filter.status();
  for (double f : {0.05, 0.1, 0.2, 0.315, 0.5}) {
    EXPECT_NEAR(filter->Gain(f) / WeightingMagnitude(Weighting::kWf, f), 1.0, 0.01) << f << " Hz";
  }
}

TEST(WeightingFilter, SteadyStateSineAmplitudeThroughTheIirEqualsItsGain) {
  // 20 s at 2 kHz; the last 10 s are far past the 0.4 Hz high-pass transient (e^-18).
  const double fs = 2000.0;
  for (double f : {1.0, 4.0, 10.0, 40.0}) {
    absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(Weighting::kWk, fs);
    ASSERT_TRUE(filter.ok());
    const std::vector<double> y = filter->Filter(Sine(20.0, fs, f));
    EXPECT_NEAR(TailAmplitude(y, fs, 10.0) / filter->Gain(f), 1.0, 1e-4) << f << " Hz";
    EXPECT_NEAR(TailAmplitude(y, fs, 10.0) / WeightingMagnitude(Weighting::kWk, f), 1.0, 0.003)
        << f << " Hz";
  }
}

TEST(WeightingFilter, DesignRejectsRatesBelowTwentyTimesTheTopCornerFrequency) {
  EXPECT_DOUBLE_EQ(MinIirSampleRate(Weighting::kWk), 2000.0);
  EXPECT_DOUBLE_EQ(MinIirSampleRate(Weighting::kWd), 2000.0);
  EXPECT_DOUBLE_EQ(MinIirSampleRate(Weighting::kWf), 12.6);
  absl::StatusOr<WeightingFilter> low = WeightingFilter::Design(Weighting::kWk, 1000.0);
  ASSERT_FALSE(low.ok());
  EXPECT_EQ(low.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(low.status().message()), HasSubstr(">= 2000 Hz"));
}

TEST(WeightInFrequencyDomain, SteadySineAt200HzSamplingHasTheAnalogAmplitude) {
  // Below the IIR's minimum rate: ApplyWeighting takes the frequency-domain path, exact up to
  // the end effects the window [10 s, 20 s) leaves out.
  const double fs = 200.0;
  for (double f : {1.0, 4.0, 10.0, 20.0, 40.0, 80.0}) {
    const std::vector<double> y = ApplyWeighting(Weighting::kWk, Sine(30.0, fs, f), fs);
    std::vector<double> middle(y.begin() + 2000, y.begin() + 4000);
    EXPECT_NEAR(TailAmplitude(middle, fs, 10.0) / WeightingMagnitude(Weighting::kWk, f), 1.0, 1e-3)
        << f << " Hz";
  }
}

TEST(WeightInFrequencyDomain, MatchesTheIirStartedFromRestAt8kHz) {
  // Both are the analog filter started from rest; at 8 kHz the IIR is within 0.1 % of it.
  const double fs = 8000.0;
  std::vector<double> x(static_cast<std::size_t>(5 * fs), 0.0);
  for (std::size_t i = 800; i < 1600; ++i) x[i] = 1.0;  // a 0.1 s pulse at t = 0.1 s
  absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(Weighting::kWk, fs);
  ASSERT_TRUE(filter.ok());
  const std::vector<double> iir = filter->Filter(x);
  const std::vector<double> fft = WeightInFrequencyDomain(Weighting::kWk, x, fs);
  double peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    peak = std::max(peak, std::abs(iir[i]));
    worst = std::max(worst, std::abs(iir[i] - fft[i]));
  }
  EXPECT_LT(worst / peak, 0.01);
}

}  // namespace
}  // namespace sprung::sim
