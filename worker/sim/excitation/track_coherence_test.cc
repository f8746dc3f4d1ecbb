// Left/right wheel tracks of an iso8608 road: coherence against the model
// gamma(n) = exp(-a n B), and the left track unchanged by the coherence parameters.
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "unsupported/Eigen/FFT"
#include "worker/sim/excitation/excitation.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kSpeed = 20.0;   // m/s
constexpr double kDx = 0.05;      // m between samples
constexpr double kLength = 20e3;  // m

ExcitationSpec Road(double track, double seed = 4) {
  ExcitationSpec spec;
  spec.type = "iso8608";
  spec.road_class = "C";
  spec.parameters = {
      {"seed", seed}, {"track", track}, {"track_width", 1.5}, {"coherence_decay", 2.0}};
  return spec;
}

std::vector<double> Profile(const ExcitationSpec& spec) {
  absl::StatusOr<std::unique_ptr<Excitation>> e =
      MakeExcitation(spec, kSpeed, kLength / kSpeed, 0.0, "e");
  EXPECT_TRUE(e.ok()) << e.status();
  std::vector<double> z(static_cast<std::size_t>(kLength / kDx));
  for (std::size_t i = 0; i < z.size() && e.ok(); ++i) {
    z[i] = (*e)->Displacement(static_cast<double>(i) * kDx / kSpeed);
  }
  return z;
}

// Welch auto- and cross-spectra (Hann, 50 % overlap, unscaled: only ratios are used).
struct Cross {
  std::vector<double> xx, yy;
  std::vector<std::complex<double>> xy;
  double dn = 0.0;
};
Cross WelchCross(const std::vector<double>& x, const std::vector<double>& y, std::size_t len) {
  Cross c;
  c.xx.assign(len / 2 + 1, 0.0);
  c.yy.assign(len / 2 + 1, 0.0);
  c.xy.assign(len / 2 + 1, 0.0);
  c.dn = 1.0 / (kDx * static_cast<double>(len));
  Eigen::FFT<double> fft;
  std::vector<double> wx(len), wy(len);
  std::vector<std::complex<double>> fx, fy;
  for (std::size_t start = 0; start + len <= x.size(); start += len / 2) {
    for (std::size_t i = 0; i < len; ++i) {
      const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / len);
      wx[i] = w * x[start + i];
      wy[i] = w * y[start + i];
    }
    fft.fwd(fx, wx);
    fft.fwd(fy, wy);
    for (std::size_t k = 0; k <= len / 2; ++k) {
      c.xx[k] += std::norm(fx[k]);
      c.yy[k] += std::norm(fy[k]);
      c.xy[k] += std::conj(fx[k]) * fy[k];
    }
  }
  return c;
}

TEST(TrackCoherence, MeasuredLeftRightCoherenceMatchesExpMinusANBSquaredInThirdOctaves) {
  // Expected band coherence with the PSD's weights Gd ~ n^-2 inside each band:
  // |sum gamma Gd|^2 / (sum Gd)^2 over the band's bins.
  const std::vector<double> left = Profile(Road(0)), right = Profile(Road(1));
  const Cross c = WelchCross(left, right, 4096);
  for (double n = 0.05; n < 2.0; n *= std::pow(2.0, 1.0 / 3.0)) {
    const double lo = n / std::pow(2.0, 1.0 / 6.0), hi = n * std::pow(2.0, 1.0 / 6.0);
    double gxx = 0, gyy = 0, model_num = 0, model_den = 0;
    std::complex<double> gxy = 0;
    for (std::size_t k = 1; k < c.xx.size(); ++k) {
      const double nk = k * c.dn;
      if (nk < lo || nk >= hi) continue;
      gxx += c.xx[k];
      gyy += c.yy[k];
      gxy += c.xy[k];
      model_num += std::exp(-2.0 * nk * 1.5) / (nk * nk);
      model_den += 1.0 / (nk * nk);
    }
    const double measured = std::norm(gxy) / (gxx * gyy);
    const double model = std::pow(model_num / model_den, 2);
    EXPECT_NEAR(measured, model, 0.05) << "band at " << n << " cycles/m";
    // Same PSD on both tracks.
    EXPECT_NEAR(gyy / gxx, 1.0, 0.15) << "band at " << n << " cycles/m";
  }
}

TEST(TrackCoherence, LeftTrackIsTheUnchangedRoadWhateverTheCoherenceParameters) {
  ExcitationSpec plain;
  plain.type = "iso8608";
  plain.road_class = "C";
  plain.parameters = {{"seed", 4}};
  absl::StatusOr<std::unique_ptr<Excitation>> a = MakeExcitation(plain, 20.0, 50.0, 0.0, "e");
  absl::StatusOr<std::unique_ptr<Excitation>> b = MakeExcitation(Road(0), 20.0, 50.0, 0.0, "e");
  absl::StatusOr<std::unique_ptr<Excitation>> r = MakeExcitation(Road(1), 20.0, 50.0, 0.0, "e");
  ASSERT_TRUE(a.ok() && b.ok() && r.ok());
  for (double t : {0.0, 1.3, 17.2, 49.9}) {
    EXPECT_EQ((*a)->Displacement(t), (*b)->Displacement(t)) << t;
    EXPECT_NE((*a)->Displacement(t), (*r)->Displacement(t)) << t;
  }
}

TEST(TrackCoherence, TrackOtherThanZeroOrOneNamesTheParameter) {
  absl::StatusOr<std::unique_ptr<Excitation>> e =
      MakeExcitation(Road(0.5), 20.0, 10.0, 0.0, "scenarios[0].channels.fr");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(e.status().message()),
              HasSubstr("scenarios[0].channels.fr.parameters.track: must be 0 (left) or 1"));
}

}  // namespace
}  // namespace sprung::sim
