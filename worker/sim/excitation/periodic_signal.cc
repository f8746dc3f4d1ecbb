#include "worker/sim/excitation/periodic_signal.h"

#include <cmath>
#include <numbers>

#include "common/status_macros.h"
#include "unsupported/Eigen/FFT"
#include "worker/sim/excitation/periodic_hermite.h"

namespace sprung::sim {

PeriodicSignal::PeriodicSignal(double spacing, std::span<const std::complex<double>> c)
    : h_(spacing) {
  const std::size_t m = c.size();
  SPRUNG_CHECK(m >= 4 && (m & (m - 1)) == 0 && spacing > 0.0);
  const double period = h_ * static_cast<double>(m);
  std::vector<std::complex<double>> bins(m, 0.0);
  for (std::size_t k = 1; k < m / 2; ++k) {
    const double w = 2.0 * std::numbers::pi * static_cast<double>(k) / period;
    bins[k] = 0.5 * c[k] * (1.0 - w);
    bins[m - k] = 0.5 * std::conj(c[k]) * (1.0 + w);
  }
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<std::complex<double>> grid(m);
  fft.inv(grid, bins);  // sum_k H_k e^{+i 2 pi j k / M}
  y_.resize(m);
  dy_.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    y_[j] = grid[j].real();
    dy_[j] = grid[j].imag();
  }
}

double PeriodicSignal::Value(double t) const {
  return HermiteValue(y_, dy_, h_, LocatePeriodic(t, h_, y_.size()));
}

double PeriodicSignal::Derivative(double t) const {
  return HermiteDerivative(y_, dy_, h_, LocatePeriodic(t, h_, y_.size()));
}

}  // namespace sprung::sim
