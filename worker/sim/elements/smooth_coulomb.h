// Smoothed Coulomb (dry) friction, F = Fc tanh(v / v_eps) (roles "force" N, "v_eps" m/s): the
// sign function with a viscous band |v| < ~v_eps that keeps the force continuous for the
// fixed-step solver. Linearised as the band's damping Fc / v_eps, so a narrow band shrinks the
// solver step (correctly: the band is stiff). Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_SMOOTH_COULOMB_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_SMOOTH_COULOMB_H_

#include <cmath>

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class SmoothCoulomb final : public ForceElement {
 public:
  // REQUIRES: v_eps > 0.
  SmoothCoulomb(double force, double v_eps) : force_(force), v_eps_(v_eps) {}
  double Force(double x, double v, const double* state) const override {
    return force_ * std::tanh(v / v_eps_);
  }
  Linearisation Linearise() const override { return {0.0, force_ / v_eps_}; }

 private:
  double force_;
  double v_eps_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_SMOOTH_COULOMB_H_
