// Cubic polynomial spring, F = k1 x + k2 x^2 + k3 x^3 (roles "k1" N/m, "k2" N/m^2, "k3" N/m^3; x
// extension, F tension). The front air spring of the multi-island GA cab suspension paper
// (docs/references.md, 002), F = A x + B x^2 + C x^3 fitted in mm and N, becomes k1 = 1e3 A,
// k2 = 1e6 B, k3 = 1e9 C. F(0) = 0, so the static ride position is an equilibrium. Linearisation
// about zero: stiffness k1. Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_POLYNOMIAL_SPRING_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_POLYNOMIAL_SPRING_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class PolynomialSpring final : public ForceElement {
 public:
  PolynomialSpring(double k1, double k2, double k3) : k1_(k1), k2_(k2), k3_(k3) {}
  double Force(double x, double v, const double* state) const override {
    return x * (k1_ + x * (k2_ + x * k3_));  // Horner form
  }
  Linearisation Linearise() const override { return {k1_, 0.0}; }

 private:
  double k1_;
  double k2_;
  double k3_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_POLYNOMIAL_SPRING_H_
