// A random road profile with a one-sided displacement PSD Gd(n) = gd_n0 (n / n0)^-w on
// [n_min, n_max] (ISO 8608 form, n0 = 0.1 cycles/m), synthesised once as a periodic sum of
// cosines with random phases by one inverse FFT and then evaluated anywhere by cubic Hermite
// interpolation. Immutable after Synthesise; thread-safe.
//
// Synthesis: period L = M dx with dx = 1 / (8 n_max) (8 grid points per shortest wavelength)
// and M the smallest power of two with L >= max(min_length, 10 / n_min). Components sit at
// n_k = k / L for every k with n_min <= n_k <= n_max, amplitude sqrt(2 Gd(n_k) / L) and phase
// 2 pi u_k, u_k drawn in increasing k from Random (common/random.h)(seed). The height z and the slope
// dz/dx are computed exactly on the grid (one complex IFFT carries both: z in the real part,
// dz/dx in the imaginary part), so the Hermite interpolant is C1 and its slope consistent with
// its height. Same inputs, same road, on every machine (up to libm rounding in the twiddles).
#ifndef SPRUNG_WORKER_SIM_EXCITATION_RANDOM_ROAD_H_
#define SPRUNG_WORKER_SIM_EXCITATION_RANDOM_ROAD_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::sim {

struct RoadSpectrum {
  double gd_n0 = 256e-6;  // m^3, Gd at n0 = 0.1 cycles/m (ISO 8608 class C mean)
  double waviness = 2.0;  // w
  double n_min = 0.011;   // cycles/m
  double n_max = 2.83;    // cycles/m
  std::uint64_t seed = 1;
};

// The right-hand track of a road whose left-hand track is RandomRoad::Synthesise(spectrum):
// the same amplitudes at every n_k, the left phase turned by s_k acos(gamma(n_k)), s_k = +-1
// equally likely (drawn in increasing k from Random(~seed), a stream no left-track
// seed <= 2^53 uses), with the exponential coherence model gamma(n) = exp(-decay n width).
// Then E[conj(Z_L) Z_R] = gamma |Z|^2 at every n while both tracks keep the exact ISO 8608 PSD:
// the band-averaged coherence |G_LR|^2 / (G_LL G_RR) is gamma^2.
struct TrackCoherence {
  double track_width = 1.5;  // m, between the wheel tracks
  double decay = 2.0;        // a in exp(-a n B), dimensionless
};

class RandomRoad {
 public:
  // Largest grid: 2^22 points (64 MiB of spectrum while synthesising).
  static constexpr int kMaxLog2Points = 22;

  // REQUIRES: 0 < n_min < n_max, gd_n0 > 0, all finite. Fails (INVALID_ARGUMENT, no field
  // prefix) when min_length needs more than 2^kMaxLog2Points grid points.
  // With `right` set: that road's right-hand track (TrackCoherence), on the same grid.
  static absl::StatusOr<RandomRoad> Synthesise(const RoadSpectrum& spectrum, double min_length,
                                               const TrackCoherence* right = nullptr);

  // Height (m) and slope dz/dx at distance x (m); periodic with Period().
  double Height(double x) const;
  double Slope(double x) const;
  // Both at once (one grid lookup), bit-identical to Height and Slope.
  void HeightAndSlope(double x, double* height, double* slope) const;
  double Period() const { return dx_ * static_cast<double>(z_.size()); }
  double GridSpacing() const { return dx_; }

 private:
  RandomRoad(double dx, std::vector<double> z, std::vector<double> dz)
      : dx_(dx), z_(std::move(z)), dz_(std::move(dz)) {}

  double dx_;
  std::vector<double> z_;   // m
  std::vector<double> dz_;  // m/m
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_RANDOM_ROAD_H_
