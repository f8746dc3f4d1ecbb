#include "worker/sim/metrics/welch.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

// A fixed linear congruential stream turned into approximately Gaussian noise (sum of 12
// uniforms): deterministic and library-independent, which is all this test needs.
std::vector<double> WhiteNoise(std::size_t n, std::uint64_t seed) {
  std::vector<double> x(n);
  std::uint64_t s = seed;
  for (double& v : x) {
    double sum = 0.0;
    for (int i = 0; i < 12; ++i) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      sum += static_cast<double>(s >> 11) * 0x1.0p-53;
    }
    v = sum - 6.0;
  }
  return x;
}

double MeanSquare(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ms = 0.0;
  for (double v : x) ms += (v - mean) * (v - mean);
  return ms / static_cast<double>(x.size());
}

double Sum(const Spectrum& s) {
  double total = 0.0;
  for (double p : s.psd) total += p;
  return total * s.df;
}

std::vector<double> Sine(std::size_t n, double fs, double amplitude, double f) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = amplitude * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
  }
  return x;
}

TEST(Welch, WhiteNoisePsdIntegratesToItsVariance) {
  const std::vector<double> x = WhiteNoise(1 << 16, 7);
  const Spectrum s = Welch(x, 100.0);
  const double parseval_error = std::abs(Sum(s) / MeanSquare(x) - 1.0);
  EXPECT_LT(parseval_error, 0.01) << "Parseval error " << parseval_error;
  RecordProperty("parseval_error_percent", std::to_string(100.0 * parseval_error));
  EXPECT_NEAR(BandIntegral(s, 0.0, 50.0), Sum(s), 1e-12 * Sum(s));
}

TEST(Welch, WhiteNoisePsdIsFlatAtVarianceOverNyquist) {
  const std::vector<double> x = WhiteNoise(1 << 16, 11);
  const Spectrum s = Welch(x, 100.0);
  // Expected level: variance / (fs / 2); check a few wide bands to average the estimate.
  const double level = MeanSquare(x) / 50.0;
  for (double f : {5.0, 15.0, 25.0, 35.0, 45.0}) {
    EXPECT_NEAR(BandIntegral(s, f - 2.5, f + 2.5) / 5.0, level, 0.05 * level) << f;
  }
}

TEST(Welch, SinePutsHalfItsSquaredAmplitudeIntoTheBandAroundItsFrequency) {
  const double fs = 200.0, amplitude = 0.3, f = 12.34;
  const Spectrum s = Welch(Sine(1 << 14, fs, amplitude, f), fs);
  const double power = amplitude * amplitude / 2.0;
  EXPECT_NEAR(BandIntegral(s, f - 6 * s.df, f + 6 * s.df), power, 1e-3 * power);
  EXPECT_NEAR(Sum(s), power, 2e-3 * power);
  // Far from the line the spectrum is empty but for window leakage.
  EXPECT_LT(BandIntegral(s, 30.0, 100.0), 1e-6 * power);
}

TEST(Welch, BinCentredSineIsExactToRounding) {
  // With the frequency on a bin centre and whole segments, every segment holds an integer
  // number of periods and the Hann window's Parseval identity is exact.
  const double fs = 128.0;
  const std::vector<double> x = Sine(4096, fs, 2.0, 8.0);
  WelchOptions options;
  options.segment_length = 256;
  const Spectrum s = Welch(x, fs, options);
  EXPECT_DOUBLE_EQ(s.df, 0.5);
  EXPECT_NEAR(Sum(s), 2.0, 1e-9);
}

TEST(Welch, DefaultSegmentIsLargestPowerOfTwoWithinAQuarter) {
  const Spectrum s = Welch(std::vector<double>(10000, 0.0), 1000.0);
  EXPECT_EQ(s.psd.size(), 2048u / 2 + 1);
  EXPECT_DOUBLE_EQ(s.df, 1000.0 / 2048.0);
  EXPECT_DOUBLE_EQ(s.nyquist, 500.0);
}

TEST(Welch, MeanDetrendingRemovesAnOffset) {
  std::vector<double> x = Sine(4096, 100.0, 1.0, 10.0);
  for (double& v : x) v += 5.0;
  const Spectrum detrended = Welch(x, 100.0);
  EXPECT_NEAR(Sum(detrended), 0.5, 0.01);
  WelchOptions keep;
  keep.detrend_mean = false;
  const Spectrum raw = Welch(x, 100.0, keep);
  // The offset's 25 units^2 land in the lowest bins (Hann spreads DC over bins 0 and 1).
  EXPECT_NEAR(Sum(raw), 25.5, 0.1);
  EXPECT_GT(BandIntegral(raw, 0.0, 1.0), 20.0);
}

TEST(Welch, OddSegmentLengthKeepsParsevalOverTheBand) {
  const std::vector<double> x = WhiteNoise(5001, 3);
  WelchOptions options;
  options.segment_length = 255;
  const Spectrum s = Welch(x, 10.0, options);
  EXPECT_EQ(s.psd.size(), 128u);
  EXPECT_NEAR(BandIntegral(s, 0.0, 5.0), Sum(s), 1e-12 * Sum(s));
}

TEST(BandIntegral, WeightsPartialBinsByOverlap) {
  Spectrum s;
  s.df = 1.0;
  s.psd = {0.0, 2.0, 2.0, 2.0, 0.0};  // bins at 0..4 Hz, Nyquist 4 Hz
  EXPECT_DOUBLE_EQ(BandIntegral(s, 1.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(BandIntegral(s, 0.5, 3.5), 6.0);
  EXPECT_DOUBLE_EQ(BandIntegral(s, 1.25, 1.75), 1.0);
  EXPECT_DOUBLE_EQ(BandIntegral(s, 3.0, 2.0), 0.0);
}

TEST(SpectrumCache, GivesWelchsSpectrumOncePerRecordAndWindow) {
  const std::vector<double> x = WhiteNoise(4096, 7);
  SpectrumCache cache;
  const Spectrum& first = cache.Get(x, 500.0);
  const Spectrum direct = Welch(x, 500.0);
  EXPECT_EQ(first.psd, direct.psd);
  EXPECT_EQ(first.df, direct.df);
  EXPECT_EQ(&cache.Get(x, 500.0), &first);  // the same spectrum, not computed again
  // Another window of the record or another rate is another spectrum.
  const std::span<const double> head(x.data(), 2048);
  EXPECT_EQ(cache.Get(head, 500.0).psd, Welch(head, 500.0).psd);
  EXPECT_NE(cache.Get(head, 500.0).psd.size(), first.psd.size());
  EXPECT_EQ(cache.Get(x, 250.0).df, direct.df / 2.0);
}

}  // namespace
}  // namespace sprung::sim
