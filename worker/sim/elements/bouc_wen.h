// Bouc-Wen hysteresis (Wen 1976, the classic form):
//
//     F  = alpha k x + (1 - alpha) k z
//     z' = A v - beta |v| |z|^(n-1) z - gamma v |z|^n
//
// z (m) is the hysteretic displacement; it saturates at z_u = (A / (beta + gamma))^(1/n), so the
// hysteretic force is bounded by (1 - alpha) k z_u. The loop dissipates energy when
// beta + gamma > 0 and beta >= |gamma| (the usual conditions; not enforced: the roles admit the
// whole family).
//
// Roles: k (N/m), alpha (-, post- to pre-yield stiffness ratio), a (-, the A above),
// beta and gamma (1/m^n), n (-, >= 1 so that |z|^(n-1) stays finite at z = 0).
// Linearise: the small-amplitude tangent k (alpha + (1 - alpha) A) (z follows A x near zero).
// InternalRate: z' has no rate of its own (it is rate-independent); its stiffness in z grows with
// |v|, so the rate reported is n (beta + |gamma|) z_u^(n-1) at |v| = 1 m/s. Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_BOUC_WEN_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_BOUC_WEN_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class BoucWen final : public ForceElement {
 public:
  // REQUIRES: n >= 1.
  BoucWen(double k, double alpha, double a, double beta, double gamma, double n)
      : k_(k), alpha_(alpha), a_(a), beta_(beta), gamma_(gamma), n_(n) {}
  int StateSize() const override { return 1; }
  void InitialState(double* state) const override { state[0] = 0.0; }
  double Force(double x, double v, const double* state) const override {
    return alpha_ * k_ * x + (1.0 - alpha_) * k_ * state[0];
  }
  void StateDerivative(double x, double v, const double* state, double* dstate) const override;
  Linearisation Linearise() const override { return {k_ * (alpha_ + (1.0 - alpha_) * a_), 0.0}; }
  double InternalRate() const override;

 private:
  double k_, alpha_, a_, beta_, gamma_, n_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_BOUC_WEN_H_
