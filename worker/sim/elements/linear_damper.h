// Linear viscous damper, F = c v (role "c", N s/m). Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_DAMPER_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_DAMPER_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class LinearDamper final : public ForceElement {
 public:
  explicit LinearDamper(double c) : c_(c) {}
  double Force(double x, double v, const double* state) const override { return c_ * v; }
  Linearisation Linearise() const override { return {0.0, c_}; }
  bool IsLinear() const override { return true; }

 private:
  double c_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_DAMPER_H_
