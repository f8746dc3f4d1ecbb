// A damper in series with a rubber top mount: the strut of Kaldas et al. (docs/references.md, 000,
// eqs. 3-7). The damper acts between the connection's second point (the wheel) and a massless node
// Xk, the mount between Xk and the first point (the body); the force through both is the same.
//
//   mount deflection  y = x_body - Xk   (the top-mount deformation, TMD; extension positive)
//   mount force       Fm = ke1 y + ke2 y^2 + ke3 y^3          (elastic, eq. 5)
//                        + Berg(y; xs, Ffrs)                  (friction, eq. 6, BergLaw)
//                        + kd (y - yc)                        (Maxwell viscous part, eq. 7)
//   Maxwell damper    fd cd yc' = kd (y - yc)
//   damper            D(x' - y') = Fm,  D = DamperLaw {c, cp, eta, n}
//
// Method: the massless node is solved exactly by making y a state. The mount force depends only
// on y and the mount's states (never on y'), and D is strictly increasing, so the series
// condition D(x' - y') = Fm(y, ...) gives the ODE
//
//     y' = x' - D^-1(Fm(y, yc, xs, Ffrs))
//
// which RK4 integrates with the model; no algebraic loop, no iteration over the node. Its own
// rate is (mount tangent stiffness) / (damper slope): with a mount of ~1e6 N/m and a damper of
// 1500 N s/m about 700 1/s, well inside the solver's step rule. A rigid mount (ke1 -> inf)
// drives y to Fm / ke1 -> 0 and the element to the damper alone; a soft one filters the damper.
//
// State (5): [0] y, [1] yc, [2..4] the Berg state of the friction part (reset in AfterStep at a
// reversal of y', computed from the same inverse). The connection's force is Fm.
//
// Roles: c, cp, eta, n (damper), ke1 (N/m), ke2 (N/m^2), ke3 (N/m^3), ffr_max (N), x_fr (m),
// kd (N/m), cd (N s/m), fd (-, scales the Maxwell damping).
// Linearise: the low-frequency equivalent, the damper alone {0, D'(0)} (the mount is rigid
// compared with the damper below its corner frequency ke1 / c). InternalRate: a Gershgorin bound
// on the (y, yc) subsystem at zero deflection. Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_SERIES_DAMPER_MOUNT_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_SERIES_DAMPER_MOUNT_H_

#include "worker/sim/elements/berg_friction.h"
#include "worker/sim/elements/damper_law.h"
#include "worker/sim/elements/element.h"

namespace sprung::sim {

struct TopMount {
  double ke1 = 0.0, ke2 = 0.0, ke3 = 0.0;  // N/m, N/m^2, N/m^3
  BergLaw friction;
  double kd = 0.0;  // N/m, Maxwell spring
  double cd = 1.0;  // N s/m, Maxwell damper (times fd)
  double fd = 1.0;  // -, Kaldas et al.'s scale of the viscous part
};

class SeriesDamperMount final : public ForceElement {
 public:
  enum StateIndex { kMountDeflection = 0, kMaxwell = 1, kFriction = 2, kStateSize = 5 };

  // REQUIRES: damper.scale * damper.c > 0, mount.cd * mount.fd > 0, mount.friction.x_fr > 0.
  SeriesDamperMount(DamperLaw damper, TopMount mount) : damper_(damper), mount_(mount) {}

  int StateSize() const override { return kStateSize; }
  void InitialState(double* state) const override;
  double Force(double x, double v, const double* state) const override { return MountForce(state); }
  void StateDerivative(double x, double v, const double* state, double* dstate) const override;
  void AfterStep(double x, double v, double* state) const override;
  Linearisation Linearise() const override { return {0.0, damper_.LinearDamping()}; }
  double InternalRate() const override;

  // The top-mount deformation y (m) and the force through the strut (N, tension positive), for
  // models that report them. REQUIRES: `state` is this element's slice.
  static double MountDeflection(const double* state) { return state[kMountDeflection]; }
  // Quantity 0: the mount deflection (registered as "mount_deflection").
  double Quantity(int index, double x, double v, const double* state) const override {
    return MountDeflection(state);
  }
  double MountForce(const double* state) const;
  // The damper's own extension rate x' - y' for connection rate v.
  double DamperRate(const double* state) const { return damper_.Velocity(MountForce(state)); }

 private:
  DamperLaw damper_;
  TopMount mount_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_SERIES_DAMPER_MOUNT_H_
