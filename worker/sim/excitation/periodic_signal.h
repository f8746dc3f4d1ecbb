// A real periodic signal y(t) = sum_k Re(c_k exp(i 2 pi k t / P)) held on a grid of M points
// (spacing h, period P = M h) with its exact derivative there, and evaluated anywhere by cubic
// Hermite interpolation on value and derivative, so Derivative() is the exact derivative of
// Value() (C1), as the solver's RK4 stages need. One complex inverse FFT yields both: with
// H_k = c_k (1 - w_k) / 2 and H_{M-k} = conj(c_k) (1 + w_k) / 2, w_k = 2 pi k / P, the IFFT is
// y + i dy/dt on the grid. Immutable after construction; thread-safe.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_SIGNAL_H_
#define SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_SIGNAL_H_

#include <complex>
#include <span>
#include <vector>

namespace sprung::sim {

class PeriodicSignal {
 public:
  // c[k], k = 1 .. M/2 - 1, are the one-sided complex amplitudes; c[0] and c[M/2 ..] must be
  // zero (no mean, nothing at the grid's Nyquist). REQUIRES: M = c.size() a power of two >= 4,
  // spacing > 0.
  PeriodicSignal(double spacing, std::span<const std::complex<double>> c);

  double Value(double t) const;
  double Derivative(double t) const;
  double Period() const { return h_ * static_cast<double>(y_.size()); }
  double Spacing() const { return h_; }

 private:
  double h_;
  std::vector<double> y_, dy_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_PERIODIC_SIGNAL_H_
