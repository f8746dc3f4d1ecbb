// Cubic Hermite interpolation of a periodic signal held on a grid of n points (spacing h) as
// values y and exact derivatives dy, shared by PeriodicSignal and RandomRoad. The interpolant
// is C1 and HermiteDerivative is the exact derivative of HermiteValue, as the solver's RK4
// stages need. Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_HERMITE_H_
#define SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_HERMITE_H_

#include <cmath>
#include <cstddef>
#include <span>

namespace sprung::sim {

// Grid index j and fraction s in [0, 1) with t = (j + s) h modulo the period n h.
struct HermiteCell {
  std::size_t j;
  double s;
};

// REQUIRES: n a power of two, so the wrap is a mask (two's complement for cells < 0).
inline HermiteCell LocatePeriodic(double t, double h, std::size_t n) {
  const double u = t / h;
  const double cell = std::floor(u);
  return {static_cast<std::size_t>(static_cast<long long>(cell)) & (n - 1), u - cell};
}

// REQUIRES: y.size() == dy.size(), a power of two; c from LocatePeriodic with that size.
inline double HermiteValue(std::span<const double> y, std::span<const double> dy, double h,
                           HermiteCell c) {
  const std::size_t j = c.j, k = (j + 1) & (y.size() - 1);
  const double s = c.s, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y[j] + (s3 - 2 * s2 + s) * h * dy[j] + (-2 * s3 + 3 * s2) * y[k] +
         (s3 - s2) * h * dy[k];
}

inline double HermiteDerivative(std::span<const double> y, std::span<const double> dy, double h,
                                HermiteCell c) {
  const std::size_t j = c.j, k = (j + 1) & (y.size() - 1);
  const double s = c.s, s2 = s * s;
  return (6 * s2 - 6 * s) * (y[j] - y[k]) / h + (3 * s2 - 4 * s + 1) * dy[j] +
         (3 * s2 - 2 * s) * dy[k];
}

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_HERMITE_H_
