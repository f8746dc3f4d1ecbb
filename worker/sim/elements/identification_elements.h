// Force elements the identification library (coordinator/identification/effects.h) needs and
// the other families lack: terms that add to a connection's linear damper without changing its
// symmetric part. Both are memoryless; immutable; thread-safe.
//
//   asymmetric_damper  F = d |v|, smoothed as d v tanh(v / v_eps): with a linear damper c the
//                      connection damps c + d in rebound (v > 0) and c - d in compression.
//   power_damper       F = cp |v|^n sgn v for |v| >= v_eps, the straight line through zero and
//                      F(+-v_eps) below (|v|^n with n < 1 has an infinite slope at 0).
//   reference_stop     compression stop F = -f_ref ((-x - gap) / delta_ref)^p for x < -gap: the
//                      bump_stop law with k = f_ref / delta_ref^p, parametrised by the force at
//                      a reference overlap so that the force level and the progression are
//                      nearly uncorrelated in a fit (k and p of bump_stop trade off strongly).
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_IDENTIFICATION_ELEMENTS_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_IDENTIFICATION_ELEMENTS_H_

#include <cmath>
#include <vector>

#include "worker/sim/elements/element.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/travel_elements.h"

namespace sprung::sim {

class AsymmetricDamper final : public ForceElement {
 public:
  // REQUIRES: v_eps > 0.
  AsymmetricDamper(double d, double v_eps) : d_(d), v_eps_(v_eps) {}
  double Force(double x, double v, const double* state) const override {
    return d_ * v * std::tanh(v / v_eps_);
  }
  // F'(0) = 0: the term has no linear part.
  Linearisation Linearise() const override { return {0.0, 0.0}; }

 private:
  double d_, v_eps_;
};

class PowerDamper final : public ForceElement {
 public:
  // REQUIRES: n > 0, v_eps > 0.
  PowerDamper(double cp, double n, double v_eps) : cp_(cp), n_(n), v_eps_(v_eps) {}
  double Force(double x, double v, const double* state) const override {
    const double a = std::abs(v);
    if (a < v_eps_) return cp_ * std::pow(v_eps_, n_ - 1.0) * v;
    return std::copysign(cp_ * std::pow(a, n_), v);
  }
  Linearisation Linearise() const override { return {0.0, cp_ * std::pow(v_eps_, n_ - 1.0)}; }

 private:
  double cp_, n_, v_eps_;
};

class ReferenceStop final : public ForceElement {
 public:
  // REQUIRES: delta_ref > 0, exponent >= 1.
  ReferenceStop(double gap, double f_ref, double delta_ref, double exponent)
      : gap_(gap), f_ref_(f_ref), delta_ref_(delta_ref), p_(exponent) {}
  double Force(double x, double v, const double* state) const override {
    return x < -gap_ ? -StopForce(-x - gap_, f_ref_, delta_ref_, p_) : 0.0;
  }
  Linearisation Linearise() const override { return {0.0, 0.0}; }
  std::optional<PiecewiseAffine> Pieces() const override {
    if (p_ != 1.0) return std::nullopt;
    return LinearStopPieces(gap_, f_ref_ / delta_ref_, 0.0, 0.0);
  }

 private:
  double gap_, f_ref_, delta_ref_, p_;
};

// Registers asymmetric_damper, power_damper and reference_stop.
void AddIdentificationElementTypes(std::vector<ElementType>* types);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_IDENTIFICATION_ELEMENTS_H_
