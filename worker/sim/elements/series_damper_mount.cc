#include "worker/sim/elements/series_damper_mount.h"

#include <algorithm>
#include <cmath>

namespace sprung::sim {

void SeriesDamperMount::InitialState(double* state) const {
  state[kMountDeflection] = 0.0;
  state[kMaxwell] = 0.0;
  BergLaw::InitialState(state + kFriction);
}

double SeriesDamperMount::MountForce(const double* state) const {
  const double y = state[kMountDeflection];
  const double elastic = y * (mount_.ke1 + y * (mount_.ke2 + y * mount_.ke3));
  const double viscous = mount_.kd * (y - state[kMaxwell]);
  return elastic + mount_.friction.Force(y, state + kFriction) + viscous;
}

void SeriesDamperMount::StateDerivative(double x, double v, const double* state,
                                        double* dstate) const {
  // The series condition: the damper carries the mount force, so its rate is D^-1(Fm) and the
  // node (hence the mount) moves by what is left of the connection's rate.
  dstate[kMountDeflection] = v - DamperRate(state);
  dstate[kMaxwell] =
      mount_.kd * (state[kMountDeflection] - state[kMaxwell]) / (mount_.cd * mount_.fd);
  // The friction references move only in AfterStep.
  dstate[kFriction] = dstate[kFriction + 1] = dstate[kFriction + 2] = 0.0;
}

void SeriesDamperMount::AfterStep(double x, double v, double* state) const {
  const double mount_rate = v - DamperRate(state);
  mount_.friction.AfterStep(state[kMountDeflection], mount_rate, state + kFriction);
}

double SeriesDamperMount::InternalRate() const {
  // Jacobian of (y', yc') at zero deflection, with s the damper's smallest slope:
  //   [ -(ke1 + kf + kd) / s    kd / s ]
  //   [   kd / (cd fd)       -kd / (cd fd) ]
  // Gershgorin: every eigenvalue within max(row sums of |entries|). A progressive mount
  // (ke2, ke3) stiffens beyond this; the solver's 20 steps per period leave a factor ~9 to RK4's
  // stability limit on the real axis.
  const double s = damper_.MinSlope();
  const double k = mount_.ke1 + mount_.friction.Stiffness() + mount_.kd;
  const double maxwell = mount_.kd / (mount_.cd * mount_.fd);
  return std::max((k + mount_.kd) / s, 2.0 * maxwell);
}

}  // namespace sprung::sim
