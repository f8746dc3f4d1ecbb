// ISO 2631-1's additional weightings Wc (seat-back x), We (rotational) and Wj (recumbent head,
// vertical). docs/references.md has no table values for them, so the reference here is an
// independent closed form: |W|^2 as a product of real magnitudes, written out from the
// standard's Annex A factors and its Table A.2 parameters (typed in again below, so a slip in
// iso2631.cc's table is caught too), evaluated in Hz with no complex arithmetic. The analog
// response must equal it to rounding, and the digital filters applied at simulation rates
// must match it within the 2 % at every one-third-octave centre from 0.5 to 80 Hz.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/metrics/iso2631.h"
#include "worker/sim/metrics/metric.h"
#include "worker/sim/metrics/weighting_filter.h"

namespace sprung::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ISO 2631-1:1997 Table A.2, rows Wc, We, Wj (f in Hz; inf drops the term or the factor).
struct Row {
  Weighting weighting;
  double f1, f2, f3, f4, q4, f5, q5, f6, q6;
};
constexpr Row kRows[] = {
    {Weighting::kWc, 0.4, 100, 8.0, 8.0, 0.63, kInf, 0, kInf, 0},
    {Weighting::kWe, 0.4, 100, 1.0, 1.0, 0.63, kInf, 0, kInf, 0},
    {Weighting::kWj, 0.4, 100, kInf, kInf, 0, 3.75, 0.91, 5.32, 0.91},
};

// Nominal one-third-octave centres 0.5 .. 80 Hz (ISO 2631-1 Tables 3 and 4 use these).
constexpr double kCentres[] = {0.5, 0.63, 0.8, 1,  1.25, 1.6, 2,    2.5, 3.15, 4,  5, 6.3,
                               8,   10,   12.5, 16, 20,   25,  31.5, 40,  50,   63, 80};

// |W(j 2 pi f)| from |a + j b|^2 = a^2 + b^2 of each factor, the 2 pi cancelling in every ratio.
double ClosedFormMagnitude(const Row& r, double f) {
  const double f2sq = f * f;
  // Butterworth high- and low-pass, Q = 1/sqrt(2).
  auto butterworth = [f2sq](double fc) {
    return (fc * fc - f2sq) * (fc * fc - f2sq) + 2 * fc * fc * f2sq;
  };
  const double hh = f2sq * f2sq / butterworth(r.f1);
  const double hl = std::pow(r.f2, 4) / butterworth(r.f2);
  double ht = 1.0;
  if (std::isfinite(r.f4)) {
    const double u = f / r.f4;
    const double num = std::isfinite(r.f3) ? 1.0 + (f / r.f3) * (f / r.f3) : 1.0;
    ht = num / ((1 - u * u) * (1 - u * u) + (u / r.q4) * (u / r.q4));
  }
  double hs = 1.0;
  if (std::isfinite(r.f5)) {
    auto resonance = [f2sq](double fc, double q) {
      return (fc * fc - f2sq) * (fc * fc - f2sq) + f2sq * fc * fc / (q * q);
    };
    hs = resonance(r.f5, r.q5) / resonance(r.f6, r.q6);
  }
  return std::sqrt(hh * hl * ht * hs);
}

// Amplitude of the f Hz component of y over its last `seconds`, by least squares on
// sin and cos (exact for a pure sine whatever the number of periods in the span).
double Amplitude(const std::vector<double>& y, double fs, double f, double seconds) {
  const auto n = static_cast<std::size_t>(std::llround(seconds * fs));
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t i = y.size() - n; i < y.size(); ++i) {
    const double phase = 2 * std::numbers::pi * f * static_cast<double>(i) / fs;
    const double s = std::sin(phase), c = std::cos(phase);
    ss += s * s;
    cc += c * c;
    sc += s * c;
    ys += y[i] * s;
    yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

TEST(AdditionalWeightings, AnalogResponseEqualsTheIndependentClosedFormOfTableA2) {
  for (const Row& r : kRows) {
    for (double f : kCentres) {
      EXPECT_NEAR(WeightingMagnitude(r.weighting, f) / ClosedFormMagnitude(r, f), 1.0, 1e-12)
          << WeightingName(r.weighting) << " at " << f << " Hz";
    }
  }
}

TEST(AdditionalWeightings, DigitalFiltersMatchTheClosedFormWithinTwoPercentFromHalfTo80Hz) {
  // 2 kHz takes the IIR path (20 x f2 = 100 Hz), 500 Hz the frequency-domain path. A 20 s
  // sine, fitted over the last 8 s, well after the 0.4 Hz high-pass transient (e^-21).
  double worst[2] = {0.0, 0.0};
  const double rates[2] = {2000.0, 500.0};
  for (int k = 0; k < 2; ++k) {
    const double fs = rates[k];
    for (const Row& r : kRows) {
      for (double f : kCentres) {
        std::vector<double> x(static_cast<std::size_t>(20.0 * fs));
        for (std::size_t i = 0; i < x.size(); ++i) {
          x[i] = std::sin(2 * std::numbers::pi * f * static_cast<double>(i) / fs);
        }
        const std::vector<double> y = ApplyWeighting(r.weighting, x, fs);
        const double error = Amplitude(y, fs, f, 8.0) / ClosedFormMagnitude(r, f) - 1.0;
        worst[k] = std::max(worst[k], std::abs(error));
        EXPECT_LT(std::abs(error), 0.02)
            << WeightingName(r.weighting) << " at " << f << " Hz, fs " << fs;
      }
    }
  }
  // Measured (docs/excitations-and-metrics.md): IIR and frequency-domain worst errors.
  RecordProperty("worst_iir_error", std::to_string(worst[0]));
  RecordProperty("worst_fd_error", std::to_string(worst[1]));
  std::printf("worst relative error: IIR at 2 kHz %.3g, frequency domain at 500 Hz %.3g\n",
              worst[0], worst[1]);
}

TEST(AdditionalWeightings, NamesParseAndWeightedRmsUsesThem) {
  for (const char* name : {"wc", "we", "wj"}) {
    absl::StatusOr<Weighting> w = ParseWeighting(name);
    ASSERT_TRUE(w.ok()) << name;
    EXPECT_EQ(WeightingName(*w), name);
  }
  // weighted_rms with Wj of a 10 Hz sine at 500 Hz: A / sqrt(2) |Wj(10)|.
  MetricSpec spec;
  spec.kind = "weighted_rms";
  spec.weighting = "wj";
  spec.t_start = 10.0;
  std::vector<double> x(10000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 2.0 * std::sin(2 * std::numbers::pi * 10.0 * static_cast<double>(i) / 500.0);
  }
  absl::StatusOr<double> v = ComputeMetric(spec, x, 500.0);
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_NEAR(*v, 2.0 / std::sqrt(2.0) * ClosedFormMagnitude(kRows[2], 10.0), 1e-4);
}

}  // namespace
}  // namespace sprung::sim
