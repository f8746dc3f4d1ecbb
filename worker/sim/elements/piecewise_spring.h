// Piecewise spring of the rear air spring in the multi-island GA cab suspension paper
// (docs/references.md, 002): linear inside a working range [a, b], with quadratic-plus-cubic terms
// added outside it (x extension, F tension):
//
//     F = k x + d (x - b)^2 + e (x - b)^3      x > b
//     F = k x                                  a <= x <= b
//     F = k x + f (x - a)^2 + g (x - a)^3      x < a
//
// The added terms vanish with their slope at a and b, so F and dF/dx are continuous. The seed's
// constant F0 is left out: it is part of the static force, which balances the cab's weight at
// the ride position, and the seed's own bench table reads F = 0 at x = 0 (docs/models.md).
// REQUIRES: a <= 0 <= b (the registry's ranges ensure it). Linearisation about zero: k.
// Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_PIECEWISE_SPRING_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_PIECEWISE_SPRING_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class PiecewiseSpring final : public ForceElement {
 public:
  PiecewiseSpring(double k, double a, double b, double d, double e, double f, double g)
      : k_(k), a_(a), b_(b), d_(d), e_(e), f_(f), g_(g) {}

  double Force(double x, double v, const double* state) const override {
    double force = k_ * x;
    if (x > b_) {
      const double s = x - b_;
      force += s * s * (d_ + e_ * s);
    } else if (x < a_) {
      const double s = x - a_;
      force += s * s * (f_ + g_ * s);
    }
    return force;
  }
  Linearisation Linearise() const override { return {k_, 0.0}; }

 private:
  double k_;
  double a_;
  double b_;
  double d_;
  double e_;
  double f_;
  double g_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_PIECEWISE_SPRING_H_
