// Linear spring, F = k x (role "k", N/m). Negative k is allowed: it models the
// negative-stiffness mechanisms of quasi-zero-stiffness isolators (and can make a model
// statically unstable, which the solver reports as divergence). Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_SPRING_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_SPRING_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class LinearSpring final : public ForceElement {
 public:
  explicit LinearSpring(double k) : k_(k) {}
  double Force(double x, double v, const double* state) const override { return k_ * x; }
  Linearisation Linearise() const override { return {k_, 0.0}; }
  bool IsLinear() const override { return true; }

 private:
  double k_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_LINEAR_SPRING_H_
