#include "worker/sim/excitation/periodic_signal.h"

#include <cmath>
#include <numbers>

#include "common/status_macros.h"
#include "unsupported/Eigen/FFT"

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

void PeriodicSignal::Locate(double t, std::size_t* j, double* s) const {
  const double u = t / h_;
  const double cell = std::floor(u);
  *s = u - cell;
  const auto m = static_cast<long long>(y_.size());
  long long i = static_cast<long long>(cell) % m;
  if (i < 0) i += m;
  *j = static_cast<std::size_t>(i);
}

double PeriodicSignal::Value(double t) const {
  std::size_t j;
  double s;
  Locate(t, &j, &s);
  const std::size_t k = (j + 1) % y_.size();
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y_[j] + (s3 - 2 * s2 + s) * h_ * dy_[j] +
         (-2 * s3 + 3 * s2) * y_[k] + (s3 - s2) * h_ * dy_[k];
}

double PeriodicSignal::Derivative(double t) const {
  std::size_t j;
  double s;
  Locate(t, &j, &s);
  const std::size_t k = (j + 1) % y_.size();
  const double s2 = s * s;
  return (6 * s2 - 6 * s) * (y_[j] - y_[k]) / h_ + (3 * s2 - 4 * s + 1) * dy_[j] +
         (3 * s2 - 2 * s) * dy_[k];
}

}  // namespace sprung::sim
