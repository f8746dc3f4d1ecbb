// The ISO 2631-1 metric kinds of metric.h: weighted_rms, mtvv, vdv, crest_factor, total_value.
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/metrics/iso2631.h"
#include "worker/sim/metrics/metric.h"
#include "worker/sim/metrics/vibration.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

MetricSpec Iso(std::string kind, std::string weighting, double t_start = 0.0, double t_end = 0.0) {
  MetricSpec spec;
  spec.kind = std::move(kind);
  spec.weighting = std::move(weighting);
  spec.t_start = t_start;
  spec.t_end = t_end;
  return spec;
}

double Compute(const MetricSpec& spec, const std::vector<double>& x, double fs) {
  absl::StatusOr<double> v = ComputeMetric(spec, x, fs);
  EXPECT_TRUE(v.ok()) << v.status();
  return v.ok() ? *v : std::nan("");
}

// n = seconds * fs samples of A sin(2 pi f t).
std::vector<double> Sine(double seconds, double fs, double amplitude, double f) {
  std::vector<double> x(static_cast<std::size_t>(std::llround(seconds * fs)));
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = amplitude * std::sin(2.0 * kPi * f * static_cast<double>(i) / fs);
  }
  return x;
}

void ExpectInvalid(const MetricSpec& spec, const std::string& path) {
  const absl::Status status = ValidateMetric(spec, 1000.0, 20.0, "metrics[1]");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << spec.kind;
  EXPECT_THAT(std::string(status.message()), HasSubstr(path));
}

TEST(WeightedRms, OfASineIsAmplitudeOverRootTwoTimesTheWeightingMagnitude) {
  // 20 s records; the window [10, 20) s holds whole periods and leaves out the filter's
  // start-up transient. 2 kHz takes the IIR path (0.35 % worst gain error at 80 Hz, less
  // below), 200 Hz the frequency-domain path (exact gain).
  const double amplitude = 1.5;
  for (double fs : {2000.0, 200.0}) {
    const double tolerance = fs >= 2000.0 ? 4e-3 : 1e-4;
    for (Weighting w : {Weighting::kWk, Weighting::kWd}) {
      for (double f : {1.0, 2.0, 4.0, 10.0, 20.0, 40.0}) {
        const double expected = amplitude / std::sqrt(2.0) * WeightingMagnitude(w, f);
        const double got = Compute(Iso("weighted_rms", std::string(WeightingName(w)), 10.0, 20.0),
                                   Sine(20.0, fs, amplitude, f), fs);
        EXPECT_NEAR(got / expected, 1.0, tolerance)
            << WeightingName(w) << " " << f << " Hz at " << fs << " Hz";
      }
    }
  }
}

TEST(WeightedRms, WfOfASineInItsBandIsAmplitudeOverRootTwoTimesWf) {
  // 0.2 Hz, 400 s at 20 Hz (IIR path, >= 12.6 Hz); the window skips Wf's slow transient.
  const double fs = 20.0, f = 0.2;
  const double got = Compute(Iso("weighted_rms", "wf", 200.0, 400.0), Sine(400.0, fs, 1.0, f), fs);
  EXPECT_NEAR(got / (WeightingMagnitude(Weighting::kWf, f) / std::sqrt(2.0)), 1.0, 2e-3);
}

TEST(Vdv, OfAStationaryUnweightedSineIsTheFourthRootOfThreeEighthsAToTheFourTimesT) {
  // integral_0^T A^4 sin^4(w t) dt = A^4 T mean(sin^4) = 3/8 A^4 T over whole periods
  // (sin^4 = 3/8 - cos(2wt)/2 + cos(4wt)/8). The rectangle rule over whole periods sums
  // those cosines to exactly zero, so the match is to rounding.
  const double a = 1.5, seconds = 10.0, fs = 1000.0;
  const double expected = std::pow(3.0 / 8.0 * std::pow(a, 4) * seconds, 0.25);
  EXPECT_NEAR(Compute(Iso("vdv", "none"), Sine(seconds, fs, a, 2.0), fs), expected,
              1e-12 * expected);
}

TEST(Vdv, OfAWeightedSineIsTheUnweightedFormulaWithTheWeightedAmplitude) {
  const double fs = 2000.0, f = 6.3;
  const double aw = 2.0 * WeightingMagnitude(Weighting::kWk, f);
  // Window [10, 20): 63 whole periods of 6.3 Hz in 10 s.
  const double expected = std::pow(3.0 / 8.0 * std::pow(aw, 4) * 10.0, 0.25);
  EXPECT_NEAR(Compute(Iso("vdv", "wk", 10.0, 20.0), Sine(20.0, fs, 2.0, f), fs) / expected, 1.0,
              2e-3);
}

TEST(CrestFactor, OfASineIsRootTwo) {
  // 2 Hz at 1 kHz: sample 125 is the crest, exactly (up to sin's rounding).
  EXPECT_NEAR(Compute(Iso("crest_factor", "none"), Sine(10.0, 1000.0, 3.0, 2.0), 1000.0),
              std::sqrt(2.0), 1e-12);
  // Weighted, past the transient: the crest falls between samples at most pi f / fs rad away.
  EXPECT_NEAR(Compute(Iso("crest_factor", "wk", 10.0, 20.0), Sine(20.0, 2000.0, 3.0, 4.0), 2000.0),
              std::sqrt(2.0), 2e-3);
}

TEST(Mtvv, OfAStationarySineIsItsRmsTimesTheRunningAveragesRippleMaximum) {
  // The recursion m_k = e m_{k-1} + (1 - e) a_k^2 driven by a^2 = A^2/2 (1 - cos 2wt) settles
  // to A^2/2 plus a ripple of amplitude A^2/2 |G|, G = (1 - e) / (1 - e z^-1) at z = e^{j2wT}.
  // MTVV is the root of the largest m: rms sqrt(1 + |G|) (0.8 % above the RMS at 5 Hz).
  const double fs = 1000.0, f = 5.0, a = 1.0;
  const double e = std::exp(-1.0 / (fs * kMtvvTau));
  const std::complex<double> z1 = std::polar(1.0, -2.0 * (2.0 * kPi * f) / fs);
  const double ripple = (1.0 - e) / std::abs(1.0 - e * z1);
  const double rms = a / std::sqrt(2.0);
  const double mtvv = Compute(Iso("mtvv", "none"), Sine(20.0, fs, a, f), fs);
  EXPECT_NEAR(mtvv, rms * std::sqrt(1.0 + ripple), 1e-4 * rms);
  EXPECT_NEAR(mtvv / rms, 1.0, 0.01);
}

TEST(Mtvv, OfAOneSecondBurstIsWellAboveTheRecordsRms) {
  // A 1 s, 4 Hz burst of amplitude 1 in 20 s of silence: RMS sqrt(0.5 / 20) = 0.158; the
  // running mean square reaches 0.5 (1 - e^-1) at the burst's end, so MTVV ~ 0.562.
  const double fs = 1000.0;
  std::vector<double> x(20000, 0.0);
  const std::vector<double> burst = Sine(1.0, fs, 1.0, 4.0);
  std::copy(burst.begin(), burst.end(), x.begin() + 10000);
  const double rms = Compute(Iso("weighted_rms", "none"), x, fs);
  const double mtvv = Compute(Iso("mtvv", "none"), x, fs);
  EXPECT_NEAR(rms, std::sqrt(0.5 / 20.0), 1e-9);
  EXPECT_NEAR(mtvv, std::sqrt(0.5 * (1.0 - std::exp(-1.0))), 0.02);
  EXPECT_GT(mtvv, 3.0 * rms);
}

TEST(TotalValue, IsTheRootSumOfSquaresOfTheFactoredWeightedAxisRms) {
  // x at 1 Hz, y at 2 Hz (Wd), z at 4 Hz (Wk); 200 Hz sampling (frequency-domain weighting).
  const double fs = 200.0;
  const std::vector<double> x = Sine(20.0, fs, 0.5, 1.0), y = Sine(20.0, fs, 0.3, 2.0),
                            z = Sine(20.0, fs, 1.0, 4.0);
  const double axw = 0.5 / std::sqrt(2.0) * WeightingMagnitude(Weighting::kWd, 1.0);
  const double ayw = 0.3 / std::sqrt(2.0) * WeightingMagnitude(Weighting::kWd, 2.0);
  const double azw = 1.0 / std::sqrt(2.0) * WeightingMagnitude(Weighting::kWk, 4.0);
  const std::span<const double> records[] = {x, y, z};
  for (const auto& [factors, k] : std::vector<std::pair<std::string, TotalValueFactors>>{
           {"", {1.4, 1.4, 1.0}}, {"comfort", {1.0, 1.0, 1.0}}, {"2,0,1", {2.0, 0.0, 1.0}}}) {
    MetricSpec spec = Iso("total_value", factors, 10.0, 20.0);
    spec.output = "seat_x, seat_y,seat_z";
    EXPECT_EQ(MetricOutputs(spec), (std::vector<std::string>{"seat_x", "seat_y", "seat_z"}));
    absl::StatusOr<double> av = ComputeMetric(spec, records, fs);
    ASSERT_TRUE(av.ok()) << av.status();
    const double expected = std::hypot(k.kx * axw, k.ky * ayw, k.kz * azw);
    EXPECT_NEAR(*av / expected, 1.0, 1e-4) << "'" << factors << "'";
  }
}

TEST(TotalValue, NeedsThreeRecordsOfEqualLength) {
  MetricSpec spec = Iso("total_value", "");
  spec.output = "x,y,z";
  const std::vector<double> a(100, 0.0), b(99, 0.0);
  EXPECT_EQ(ComputeMetric(spec, a, 100.0).status().code(), absl::StatusCode::kInvalidArgument);
  const std::span<const double> two[] = {a, a};
  EXPECT_EQ(ComputeMetric(spec, two, 100.0).status().code(), absl::StatusCode::kInvalidArgument);
  const std::span<const double> ragged[] = {a, a, b};
  EXPECT_EQ(ComputeMetric(spec, ragged, 100.0).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ValidateIsoMetric, NamesTheWeightingOrOutputSettingAtFault) {
  ExpectInvalid(Iso("weighted_rms", ""), "metrics[1].weighting: required");
  ExpectInvalid(Iso("vdv", "wz"), "metrics[1].weighting: unknown weighting 'wz'");
  ExpectInvalid(Iso("rms", "wk"), "metrics[1].weighting: applies only to");
  ExpectInvalid(Iso("total_value", "1.4,1.4"), "metrics[1].weighting");
  MetricSpec two = Iso("total_value", "health");
  two.output = "x,y";
  ExpectInvalid(two, "metrics[1].output: total_value needs three outputs");
  MetricSpec empty_name = Iso("total_value", "health");
  empty_name.output = "x,,z";
  ExpectInvalid(empty_name, "metrics[1].output");
  MetricSpec band = Iso("mtvv", "wk");
  band.f_low = 1.0;
  ExpectInvalid(band, "metrics[1].f_low");
  EXPECT_EQ(ValidateMetric(Iso("mtvv", "wk"), 0.0, 0.0, "metrics[1]").code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ComputeIsoMetric, FailsOnANonFiniteSampleEvenOutsideTheWindow) {
  // The filter runs over the whole record, so a NaN before the window still poisons it.
  std::vector<double> x(1000, 0.0);
  x[3] = std::nan("");
  absl::StatusOr<double> v = ComputeMetric(Iso("weighted_rms", "wk", 5.0, 10.0), x, 100.0);
  EXPECT_EQ(v.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(v.status().message()), HasSubstr("sample 3 is not finite"));
}

}  // namespace
}  // namespace sprung::sim
