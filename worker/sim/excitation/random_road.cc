#include "worker/sim/excitation/random_road.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/random.h"
#include "common/status_macros.h"
#include "unsupported/Eigen/FFT"
#include "worker/sim/excitation/periodic_hermite.h"

namespace sprung::sim {
namespace {

constexpr double kN0 = 0.1;  // cycles/m, ISO 8608 reference spatial frequency

}  // namespace

absl::StatusOr<RandomRoad> RandomRoad::Synthesise(const RoadSpectrum& spectrum, double min_length,
                                                  const TrackCoherence* right) {
  SPRUNG_CHECK(spectrum.n_min > 0.0 && spectrum.n_max > spectrum.n_min);
  SPRUNG_CHECK(spectrum.gd_n0 > 0.0);
  const double dx = 1.0 / (8.0 * spectrum.n_max);
  // At least ten components in the lowest octave [n_min, 2 n_min].
  const double length = std::max(min_length, 10.0 / spectrum.n_min);
  std::size_t m = 16;
  int log2 = 4;
  while (static_cast<double>(m) * dx < length) {
    if (++log2 > kMaxLog2Points) {
      return absl::InvalidArgumentError(
          absl::StrCat("a random road of ", length, " m at ", dx, " m spacing needs more than 2^",
                       kMaxLog2Points, " grid points: shorten the duration or lower n_max"));
    }
    m *= 2;
  }
  const double period = static_cast<double>(m) * dx;
  const double two_pi = 2.0 * std::numbers::pi;

  // Hermitian pair for k and M - k so that one IFFT yields z + i dz/dx (see the header):
  // H_k = (a/2) e^{i phi} (1 - 2 pi n),  H_{M-k} = (a/2) e^{-i phi} (1 + 2 pi n).
  std::vector<std::complex<double>> spectrum_bins(m, 0.0);
  Random rng(spectrum.seed);
  Random turns(~spectrum.seed);  // only drawn from for the right-hand track
  for (std::size_t k = 1; k < m / 2; ++k) {
    const double n = static_cast<double>(k) / period;
    if (n < spectrum.n_min || n > spectrum.n_max) continue;
    const double gd = spectrum.gd_n0 * std::pow(n / kN0, -spectrum.waviness);
    const double half_a = 0.5 * std::sqrt(2.0 * gd / period);
    double phase = two_pi * rng.UniformReal();
    if (right != nullptr) {
      const double gamma = std::exp(-right->decay * n * right->track_width);
      phase += (turns.Next() >> 63 ? 1.0 : -1.0) * std::acos(gamma);
    }
    const std::complex<double> e = std::polar(1.0, phase);
    spectrum_bins[k] = half_a * e * (1.0 - two_pi * n);
    spectrum_bins[m - k] = half_a * std::conj(e) * (1.0 + two_pi * n);
  }
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<std::complex<double>> road(m);
  fft.inv(road, spectrum_bins);  // sum_k H_k e^{+i 2 pi j k / M}

  std::vector<double> z(m), dz(m);
  for (std::size_t j = 0; j < m; ++j) {
    z[j] = road[j].real();
    dz[j] = road[j].imag();
  }
  return RandomRoad(dx, std::move(z), std::move(dz));
}

double RandomRoad::Height(double x) const {
  return HermiteValue(z_, dz_, dx_, LocatePeriodic(x, dx_, z_.size()));
}

double RandomRoad::Slope(double x) const {
  return HermiteDerivative(z_, dz_, dx_, LocatePeriodic(x, dx_, z_.size()));
}

void RandomRoad::HeightAndSlope(double x, double* height, double* slope) const {
  const HermiteCell cell = LocatePeriodic(x, dx_, z_.size());
  *height = HermiteValue(z_, dz_, dx_, cell);
  *slope = HermiteDerivative(z_, dz_, dx_, cell);
}

}  // namespace sprung::sim
