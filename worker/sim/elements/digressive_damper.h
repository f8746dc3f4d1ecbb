// Digressive damper: piecewise linear force-velocity curve, one low-speed and one high-speed
// slope per direction, meeting at the knee velocity v_knee (v extension rate, F tension):
//
//     F = c_low_rebound v                                            0 <= v <= v_knee
//     F = c_low_rebound v_knee + c_high_rebound (v - v_knee)          v > v_knee
//     and likewise with the compression slopes for v < 0 (F < 0).
//
// Rebound is extension (v > 0). Linearisation about zero: the mean of the two low-speed slopes
// (the curve has a kink at 0 when they differ). Immutable; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_DIGRESSIVE_DAMPER_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_DIGRESSIVE_DAMPER_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class DigressiveDamper final : public ForceElement {
 public:
  DigressiveDamper(double c_low_compression, double c_high_compression, double c_low_rebound,
                   double c_high_rebound, double v_knee)
      : c_low_comp_(c_low_compression),
        c_high_comp_(c_high_compression),
        c_low_reb_(c_low_rebound),
        c_high_reb_(c_high_rebound),
        v_knee_(v_knee) {}

  double Force(double x, double v, const double* state) const override {
    if (v > v_knee_) return c_low_reb_ * v_knee_ + c_high_reb_ * (v - v_knee_);
    if (v >= 0.0) return c_low_reb_ * v;
    if (v >= -v_knee_) return c_low_comp_ * v;
    return -c_low_comp_ * v_knee_ + c_high_comp_ * (v + v_knee_);
  }
  Linearisation Linearise() const override { return {0.0, 0.5 * (c_low_comp_ + c_low_reb_)}; }

 private:
  double c_low_comp_;
  double c_high_comp_;
  double c_low_reb_;
  double c_high_reb_;
  double v_knee_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_DIGRESSIVE_DAMPER_H_
