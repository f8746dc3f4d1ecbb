// Asymmetric power-law damper of the multi-island GA cab suspension paper (docs/references.md,
// 002), F = c [1 + eta sgn(v)] |v|^n (v extension rate in m/s, F tension in N; roles "c" N (s/m)^n,
// "eta", "n", "v_eps" m/s).
//
// Read with the seed's signs (c < 0, eta < -1) the law is dissipative in both directions:
// extension (v > 0) gives F = c_ext v^n with c_ext = c (1 + eta) > 0, compression gives
// F = -c_comp |v|^n with c_comp = c (eta - 1) > 0. The registry admits only c <= 0 and
// eta <= -1, so every admitted value dissipates. Seed coefficients are fitted with v in mm/s:
// c_SI = c_seed 1000^n.
//
// |v|^n with n < 1 has an infinite slope at v = 0, which RK4 and the linearisation cannot use,
// so below v_eps the force is the straight line through zero and F(+-v_eps) (slope c_ext or
// c_comp times v_eps^(n - 1)). Linearisation about zero: the mean of those two slopes.
// Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_POWER_LAW_DAMPER_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_POWER_LAW_DAMPER_H_

#include <cmath>

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class PowerLawDamper final : public ForceElement {
 public:
  // REQUIRES: v_eps > 0.
  PowerLawDamper(double c, double eta, double n, double v_eps)
      : c_ext_(c * (1.0 + eta)),
        c_comp_(c * (eta - 1.0)),
        n_(n),
        v_eps_(v_eps),
        slope_ext_(c_ext_ * std::pow(v_eps, n - 1.0)),
        slope_comp_(c_comp_ * std::pow(v_eps, n - 1.0)) {}

  double Force(double x, double v, const double* state) const override {
    if (v >= v_eps_) return c_ext_ * std::pow(v, n_);
    if (v <= -v_eps_) return -c_comp_ * std::pow(-v, n_);
    return (v >= 0.0 ? slope_ext_ : slope_comp_) * v;
  }
  Linearisation Linearise() const override { return {0.0, 0.5 * (slope_ext_ + slope_comp_)}; }

 private:
  double c_ext_;   // N (s/m)^n, extension (rebound) coefficient
  double c_comp_;  // N (s/m)^n, compression coefficient
  double n_;
  double v_eps_;
  double slope_ext_;   // N s/m below v_eps
  double slope_comp_;  // N s/m below v_eps
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_POWER_LAW_DAMPER_H_
