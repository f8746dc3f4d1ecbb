// Maxwell element: a spring kd in series with a damper (the viscous part of the top mount of
// Kaldas et al., docs/references.md, 000). Internal state: the damper's displacement xc, so that
// the force through both is
//
//     F = kd (x - xc),        D(xc') = kd (x - xc)   i.e.  xc' = D^-1(kd (x - xc)),
//
// with D a DamperLaw: linear c, optionally plus a power law cp (1 + eta sgn v)|v|^n sgn v, the
// whole curve scaled by fd (Kaldas et al. scale their damping curve that way). For a linear damper
// this is c xc' = kd (x - xc), dynamic stiffness K* = kd (i w c) / (kd + i w c).
//
// Roles: kd (N/m), c (N s/m), cp (N (s/m)^n), eta (-), n (-), fd (-).
// Linearise gives the low-frequency equivalent (w << kd / c): a damper, {0, D'(0)}.
// InternalRate: kd over the law's smallest slope. Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_MAXWELL_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_MAXWELL_H_

#include "worker/sim/elements/damper_law.h"
#include "worker/sim/elements/element.h"

namespace sprung::sim {

class Maxwell final : public ForceElement {
 public:
  // REQUIRES: kd >= 0, law.scale * law.c > 0.
  Maxwell(double kd, DamperLaw law) : kd_(kd), law_(law) {}
  int StateSize() const override { return 1; }
  void InitialState(double* state) const override { state[0] = 0.0; }
  double Force(double x, double v, const double* state) const override {
    return kd_ * (x - state[0]);
  }
  void StateDerivative(double x, double v, const double* state, double* dstate) const override {
    dstate[0] = law_.Velocity(kd_ * (x - state[0]));
  }
  Linearisation Linearise() const override { return {0.0, law_.LinearDamping()}; }
  double InternalRate() const override { return kd_ / law_.MinSlope(); }

 private:
  double kd_;
  DamperLaw law_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_MAXWELL_H_
