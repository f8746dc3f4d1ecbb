// Berg's smooth friction model as used by Kaldas et al. (docs/references.md, 000, eq. 6):
// rate-independent, its force depends only on the deflection x and a reference point (xs, Ffrs)
// taken at the last reversal of motion, delta = Ffrs / Ffrmax:
//
//     F = Ffrs                                                          x == xs
//     F = Ffrs + (x - xs) / (xfr (1 - delta) + (x - xs)) (Ffrmax - Ffrs)    x >  xs
//     F = Ffrs + (x - xs) / (xfr (1 + delta) - (x - xs)) (Ffrmax + Ffrs)    x <  xs
//
// |F| < Ffrmax always, and the slope at every reference point is Ffrmax / xfr (xfr: the
// displacement over which friction develops; F reaches half of Ffrmax at x - xs = xfr from rest).
//
// Integration: there is no state derivative. Within a solver step the references are frozen, so
// F is a smooth function of x and RK4 integrates it like a nonlinear spring; AfterStep detects a
// reversal (the sign of v changes) and moves the reference to the step's end point and force,
// which keeps F continuous. The reference moves only at a reversal: the law is not invariant
// under re-referencing, so resetting on a mere pause would change the curve.
//
// BergLaw is the law on a 3-entry state [xs, Ffrs, direction of motion (+1, -1, 0 at rest)],
// reused by series_damper_mount; BergFriction is the stand-alone element (roles "ffr_max" N,
// "x_fr" m). Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_BERG_FRICTION_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_BERG_FRICTION_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

struct BergLaw {
  static constexpr int kStateSize = 3;
  double ffr_max = 0.0;  // N, >= 0
  double x_fr = 1e-3;    // m, > 0

  static void InitialState(double* state) { state[0] = state[1] = state[2] = 0.0; }
  double Force(double x, const double* state) const;
  // Resets the reference to (x, Force(x)) when the sign of v differs from the last nonzero one.
  void AfterStep(double x, double v, double* state) const;
  // Slope at any reference point, Ffrmax / xfr (N/m).
  double Stiffness() const { return ffr_max / x_fr; }
};

class BergFriction final : public ForceElement {
 public:
  // REQUIRES: ffr_max >= 0, x_fr > 0.
  BergFriction(double ffr_max, double x_fr) : law_{ffr_max, x_fr} {}
  int StateSize() const override { return BergLaw::kStateSize; }
  void InitialState(double* state) const override { BergLaw::InitialState(state); }
  double Force(double x, double v, const double* state) const override {
    return law_.Force(x, state);
  }
  void AfterStep(double x, double v, double* state) const override { law_.AfterStep(x, v, state); }
  // The small-amplitude stiffness at the reference; no viscous part.
  Linearisation Linearise() const override { return {law_.Stiffness(), 0.0}; }

 private:
  BergLaw law_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_BERG_FRICTION_H_
