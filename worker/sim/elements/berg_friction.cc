#include "worker/sim/elements/berg_friction.h"

namespace sprung::sim {

double BergLaw::Force(double x, const double* state) const {
  if (ffr_max == 0.0) return 0.0;
  const double xs = state[0];
  const double fs = state[1];
  const double delta = fs / ffr_max;
  const double d = x - xs;
  // Both denominators stay positive for |delta| <= 1 (the sign of d makes the second term add),
  // so the law has no pole; at d == 0 the branches meet at fs.
  if (d > 0.0) return fs + d / (x_fr * (1.0 - delta) + d) * (ffr_max - fs);
  if (d < 0.0) return fs + d / (x_fr * (1.0 + delta) - d) * (ffr_max + fs);
  return fs;
}

void BergLaw::AfterStep(double x, double v, double* state) const {
  const double direction = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
  // At rest the last direction is kept, so that a pause does not count as a reversal.
  if (direction == 0.0) return;
  if (state[2] != 0.0 && direction != state[2]) {
    state[1] = Force(x, state);
    state[0] = x;
  }
  state[2] = direction;
}

}  // namespace sprung::sim
