#include <cmath>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/metrics/welch.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

ExcitationSpec Noise(std::map<std::string, double> parameters) {
  ExcitationSpec spec;
  spec.type = "white_noise";
  spec.parameters = std::move(parameters);
  return spec;
}

std::unique_ptr<Excitation> Make(const ExcitationSpec& spec, double duration) {
  absl::StatusOr<std::unique_ptr<Excitation>> e = MakeExcitation(spec, 0.0, duration, 0.0, "e");
  EXPECT_TRUE(e.ok()) << e.status();
  return e.ok() ? *std::move(e) : nullptr;
}

// n samples at fs of Displacement (or Velocity).
std::vector<double> Sample(const Excitation& e, double fs, std::size_t n, bool velocity) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = velocity ? e.Velocity(t) : e.Displacement(t);
  }
  return x;
}

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

// Welch check shared by both modes: the PSD's mean in each octave of [2, 32] Hz is within
// 10 % of the flat level rms^2 / (f_high - f_low), and less than 0.5 % of the power lies
// outside [f_low, f_high].
void ExpectFlatBand(const std::vector<double>& x, double fs, double rms, double f_low,
                    double f_high) {
  WelchOptions options;
  options.segment_length = 4096;
  const Spectrum s = Welch(x, fs, options);
  const double level = rms * rms / (f_high - f_low);
  for (double f = 2.0; f < 32.0; f *= 2.0) {
    const double mean = BandIntegral(s, f, 2.0 * f) / f;
    EXPECT_NEAR(mean / level, 1.0, 0.10) << "octave from " << f << " Hz";
  }
  const double total = BandIntegral(s, 0.0, s.nyquist);
  const double in_band = BandIntegral(s, f_low, f_high);
  EXPECT_LT((total - in_band) / total, 0.005);
}

TEST(WhiteNoise, DisplacementRmsOverItsPeriodIsExactAndItsWelchPsdIsFlatInTheBand) {
  // 2 .. 40 Hz, 200 s: period 204.8 s at 1/320 s; sampled at 320 Hz over one whole period the
  // RMS is that of the grid values, exactly `rms` (Parseval) up to rounding.
  const double rms = 0.004, fs = 320.0;
  std::unique_ptr<Excitation> e =
      Make(Noise({{"rms", rms}, {"f_low", 1.0}, {"f_high", 40.0}, {"seed", 7}}), 200.0);
  ASSERT_NE(e, nullptr);
  const std::vector<double> x = Sample(*e, fs, 65536, false);
  EXPECT_NEAR(Rms(x), rms, 1e-9 * rms);
  ExpectFlatBand(x, fs, rms, 1.0, 40.0);
}

TEST(WhiteNoise, VelocityModeHasTheRmsAndFlatBandInVelocityAndDisplacementAsItsIntegral) {
  const double rms = 0.05, fs = 320.0;
  std::unique_ptr<Excitation> e = Make(
      Noise({{"rms", rms}, {"f_low", 1.0}, {"f_high", 40.0}, {"velocity", 1}, {"seed", 3}}), 200.0);
  ASSERT_NE(e, nullptr);
  const std::vector<double> v = Sample(*e, fs, 65536, true);
  EXPECT_NEAR(Rms(v), rms, 1e-9 * rms);
  ExpectFlatBand(v, fs, rms, 1.0, 40.0);
  // Velocity is the derivative of Displacement: central differences agree to O(h^2).
  const double h = 1e-7;
  for (double t : {0.3, 7.7, 123.4}) {
    const double numeric = (e->Displacement(t + h) - e->Displacement(t - h)) / (2 * h);
    EXPECT_NEAR(numeric, e->Velocity(t), 1e-5 * rms) << t;
  }
}

TEST(WhiteNoise, SameSeedGivesTheSameSignalAndAnotherSeedAnother) {
  const auto spec = [](double seed) { return Noise({{"seed", seed}}); };
  std::unique_ptr<Excitation> a = Make(spec(5), 10.0), b = Make(spec(5), 10.0),
                              c = Make(spec(6), 10.0);
  EXPECT_EQ(a->Displacement(1.234), b->Displacement(1.234));
  EXPECT_NE(a->Displacement(1.234), c->Displacement(1.234));
}

TEST(WhiteNoise, RejectsAnInvertedBandAFractionalFlagAndAFractionalSeedNamingTheParameter) {
  const std::pair<ExcitationSpec, std::string> cases[] = {
      {Noise({{"f_low", 10.0}, {"f_high", 5.0}}), "e.parameters.f_high: must exceed f_low"},
      {Noise({{"velocity", 0.5}}), "e.parameters.velocity: must be 0 or 1"},
      {Noise({{"seed", 1.5}}), "e.parameters.seed: must be an integer"},
      {Noise({{"rms", -1.0}}), "e.parameters.rms"},
  };
  for (const auto& [spec, message] : cases) {
    absl::StatusOr<std::unique_ptr<Excitation>> e = MakeExcitation(spec, 0.0, 10.0, 0.0, "e");
    ASSERT_FALSE(e.ok()) << message;
    EXPECT_EQ(e.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(e.status().message()), HasSubstr(message));
  }
}

}  // namespace
}  // namespace sprung::sim
