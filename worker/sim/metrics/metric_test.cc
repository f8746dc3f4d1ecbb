#include "worker/sim/metrics/metric.h"

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

MetricSpec Kind(std::string kind) {
  MetricSpec spec;
  spec.kind = std::move(kind);
  return spec;
}

double Compute(const MetricSpec& spec, const std::vector<double>& x, double fs) {
  absl::StatusOr<double> v = ComputeMetric(spec, x, fs);
  EXPECT_TRUE(v.ok()) << v.status();
  return v.ok() ? *v : std::nan("");
}

std::vector<double> Sine(double seconds, double fs, double amplitude, double f) {
  std::vector<double> x(static_cast<std::size_t>(seconds * fs) + 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = amplitude * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
  }
  return x;
}

// Expects ValidateMetric to fail with INVALID_ARGUMENT naming `path`.
void ExpectInvalid(const MetricSpec& spec, const std::string& path, double fs = 100.0,
                   double duration = 10.0) {
  const absl::Status status = ValidateMetric(spec, fs, duration, "metrics[2]");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << spec.kind;
  EXPECT_THAT(std::string(status.message()), HasSubstr(path));
}

TEST(MetricKinds, ListsEveryKindAndOnlyPsdBandHasABand) {
  std::set<std::string> names;
  for (const TypeInfo& kind : MetricKinds()) {
    names.insert(kind.name);
    bool has_band = false;
    for (const ParameterInfo& p : kind.parameters) has_band |= p.name == "f_low";
    EXPECT_EQ(has_band, kind.name == "psd_band") << kind.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"rms", "mean", "min", "max", "max_abs", "max_abs_deg",
                                          "peak_to_peak", "psd_band", "value", "weighted_rms",
                                          "mtvv", "vdv", "crest_factor", "total_value",
                                          "isolation_rate"}));
}

TEST(ComputeMetric, RmsOfASineIsAmplitudeOverRootTwo) {
  // 10 s of a 2 Hz sine at 1 kHz; the window [0, 10) holds whole periods exactly.
  MetricSpec spec = Kind("rms");
  spec.t_end = 10.0;
  EXPECT_NEAR(Compute(spec, Sine(10.0, 1000.0, 0.7, 2.0), 1000.0), 0.7 / std::sqrt(2.0), 1e-12);
}

TEST(ComputeMetric, ElementaryStatisticsOfAKnownRecord) {
  const std::vector<double> x = {1.0, -3.0, 2.0, 0.5};
  EXPECT_DOUBLE_EQ(Compute(Kind("mean"), x, 1.0), 0.125);
  EXPECT_DOUBLE_EQ(Compute(Kind("min"), x, 1.0), -3.0);
  EXPECT_DOUBLE_EQ(Compute(Kind("max"), x, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(Compute(Kind("max_abs"), x, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(Compute(Kind("max_abs_deg"), x, 1.0), 3.0 * 180.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(Compute(Kind("peak_to_peak"), x, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(Compute(Kind("rms"), x, 1.0), std::sqrt((1 + 9 + 4 + 0.25) / 4.0));
}

TEST(ComputeMetric, ValueOfAStaticOutputIsItsOnlySample) {
  EXPECT_DOUBLE_EQ(Compute(Kind("value"), {42.5}, 0.0), 42.5);
  EXPECT_DOUBLE_EQ(Compute(Kind("value"), {1.0, 2.0, 3.0}, 10.0), 3.0);
}

TEST(ComputeMetric, WindowIsHalfOpenAndSnapsToSampleInstants) {
  // Samples k at k / 10 s with value k: the window [0.3, 0.7) holds k = 3 .. 6.
  std::vector<double> x(11);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>(k);
  MetricSpec spec = Kind("min");
  spec.t_start = 0.3;
  spec.t_end = 0.7;
  EXPECT_DOUBLE_EQ(Compute(spec, x, 10.0), 3.0);
  spec.kind = "max";
  EXPECT_DOUBLE_EQ(Compute(spec, x, 10.0), 6.0);
  spec.kind = "value";
  EXPECT_DOUBLE_EQ(Compute(spec, x, 10.0), 6.0);
  spec.t_end = 0.0;  // to the end of the record
  spec.kind = "max";
  EXPECT_DOUBLE_EQ(Compute(spec, x, 10.0), 10.0);
}

TEST(ComputeMetric, PeakToPeakOverAWindowIsolatesTheFirstEvent) {
  // Two events: a 1.0 swing in [0, 1) s and a 3.0 swing in [2, 3) s.
  std::vector<double> x(400, 0.0);
  x[50] = 0.6;
  x[60] = -0.4;
  x[250] = 2.0;
  x[260] = -1.0;
  MetricSpec spec = Kind("peak_to_peak");
  EXPECT_DOUBLE_EQ(Compute(spec, x, 100.0), 3.0);
  spec.t_end = 1.0;
  EXPECT_DOUBLE_EQ(Compute(spec, x, 100.0), 1.0);
}

TEST(ComputeMetric, PsdBandOfASineHoldsHalfItsSquaredAmplitude) {
  MetricSpec spec = Kind("psd_band");
  spec.f_low = 4.0;
  spec.f_high = 6.0;
  const double a = 0.2;
  EXPECT_NEAR(Compute(spec, Sine(100.0, 200.0, a, 5.0), 200.0), a * a / 2.0, 1e-3 * a * a / 2);
  spec.f_low = 20.0;
  spec.f_high = 100.0;  // exactly Nyquist is allowed
  EXPECT_LT(Compute(spec, Sine(100.0, 200.0, a, 5.0), 200.0), 1e-6 * a * a);
}

TEST(ComputeMetric, EmptyWindowIsAnError) {
  MetricSpec spec = Kind("max");
  spec.name = "late";
  spec.t_start = 5.0;
  const absl::StatusOr<double> v = ComputeMetric(spec, std::vector<double>(10, 0.0), 10.0);
  EXPECT_EQ(v.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(v.status().message()), HasSubstr("metric 'late'"));
}

TEST(ComputeMetric, NonFiniteOutputIsAFailedPrecondition) {
  const absl::StatusOr<double> v =
      ComputeMetric(Kind("rms"), std::vector<double>{0.0, NAN, 1.0}, 1.0);
  EXPECT_EQ(v.status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(ValidateMetric, AcceptsGoodSpecs) {
  MetricSpec spec = Kind("psd_band");
  spec.f_low = 0.5;
  spec.f_high = 50.0;
  spec.t_start = 1.0;
  spec.t_end = 10.0;
  EXPECT_TRUE(ValidateMetric(spec, 100.0, 10.0, "metrics[0]").ok());
  EXPECT_TRUE(ValidateMetric(Kind("value"), 0.0, 0.0, "metrics[0]").ok());
}

TEST(ValidateMetric, UnknownKindNamesTheKindField) {
  ExpectInvalid(Kind("iso_rms"), "metrics[2].kind: unknown metric kind 'iso_rms' (known: rms, ");
}

TEST(ValidateMetric, UnknownKindSuggestsTheNearestAndListsEveryKind) {
  ExpectInvalid(Kind("rmss"), "metrics[2].kind: unknown metric kind 'rmss' (did you mean 'rms'? "
                              "known: rms, mean, ");
  ExpectInvalid(Kind("Max_Abs"), "(did you mean 'max_abs'? known: ");
  const std::string message(ValidateMetric(Kind("vdvv"), 100.0, 10.0, "m").message());
  for (const TypeInfo& kind : MetricKinds()) {
    EXPECT_THAT(message, HasSubstr(kind.name));
  }
}

TEST(ValidateMetric, BandAboveNyquistNamesFHigh) {
  MetricSpec spec = Kind("psd_band");
  spec.f_low = 1.0;
  spec.f_high = 50.001;
  ExpectInvalid(spec, "metrics[2].f_high: must not exceed the Nyquist frequency 50 Hz");
}

TEST(ValidateMetric, EmptyOrInvertedBandNamesFLow) {
  MetricSpec spec = Kind("psd_band");
  spec.f_low = 20.0;
  spec.f_high = 20.0;
  ExpectInvalid(spec, "metrics[2].f_low: must be below f_high");
  spec.f_low = 0.0;
  ExpectInvalid(spec, "metrics[2].f_low: must be finite and > 0");
}

TEST(ValidateMetric, WindowEndNotAfterStartNamesTEnd) {
  MetricSpec spec = Kind("rms");
  spec.t_start = 2.0;
  spec.t_end = 2.0;
  ExpectInvalid(spec, "metrics[2].t_end: must exceed t_start");
  spec.t_end = 11.0;
  ExpectInvalid(spec, "metrics[2].t_end: exceeds the scenario duration");
  spec.t_start = 10.0;
  spec.t_end = 0.0;
  ExpectInvalid(spec, "metrics[2].t_start: must be before the end");
  spec.t_start = -1.0;
  ExpectInvalid(spec, "metrics[2].t_start: must be finite and >= 0");
}

TEST(ValidateMetric, BandSettingsOnOtherKindsAreRejected) {
  MetricSpec spec = Kind("rms");
  spec.f_high = 10.0;
  ExpectInvalid(spec, "metrics[2].f_high: applies only to kind psd_band");
}

TEST(ValidateMetric, PsdBandWindowTooShortForWelchIsRejected) {
  MetricSpec spec = Kind("psd_band");
  spec.f_low = 1.0;
  spec.f_high = 10.0;
  spec.t_start = 1.0;
  spec.t_end = 1.1;  // 10 samples at 100 Hz
  ExpectInvalid(spec, "metrics[2].t_end: psd_band needs at least 16 samples");
}

}  // namespace
}  // namespace sprung::sim
