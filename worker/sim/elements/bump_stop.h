// Bump stop (jounce bumper) and rebound stop: no force while the deflection is inside the
// clearance -gap_compression <= x <= gap_rebound, then a stiff, optionally progressive spring:
//
//     F = -k (-x - gap_compression)^p     x < -gap_compression   (compression: x < 0)
//     F =  k (x - gap_rebound)^p          x >  gap_rebound
//
// Roles: gap_compression, gap_rebound (m; a gap beyond any travel disables that side),
// k (N/m^p), exponent p (-, 1 = linear). Memoryless. Linearise: zero inside a gap; a side with
// zero gap and p == 1 contributes k / 2 (the mean of the one-sided tangents). With p == 1 it is
// piecewise affine (Pieces). The solver's step
// is chosen from that linearisation, so a very stiff stop engaged far beyond it may need a
// larger SolverOptions::steps_per_period. Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_BUMP_STOP_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_BUMP_STOP_H_

#include <cmath>

#include "worker/sim/elements/element.h"
#include "worker/sim/elements/stop_pieces.h"

namespace sprung::sim {

class BumpStop final : public ForceElement {
 public:
  // REQUIRES: gaps >= 0, k >= 0, exponent >= 1.
  BumpStop(double gap_compression, double gap_rebound, double k, double exponent)
      : gap_c_(gap_compression), gap_r_(gap_rebound), k_(k), p_(exponent) {}
  double Force(double x, double v, const double* state) const override {
    if (x > gap_r_) return k_ * Power(x - gap_r_);
    if (x < -gap_c_) return -k_ * Power(-x - gap_c_);
    return 0.0;
  }
  Linearisation Linearise() const override {
    double k = 0.0;
    if (p_ == 1.0 && gap_c_ == 0.0) k += 0.5 * k_;
    if (p_ == 1.0 && gap_r_ == 0.0) k += 0.5 * k_;
    return {k, 0.0};
  }
  std::optional<PiecewiseAffine> Pieces() const override {
    if (p_ != 1.0) return std::nullopt;
    return LinearStopPieces(gap_c_, k_, gap_r_, k_);
  }

 private:
  double Power(double d) const { return p_ == 1.0 ? d : std::pow(d, p_); }
  double gap_c_, gap_r_, k_, p_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_BUMP_STOP_H_
