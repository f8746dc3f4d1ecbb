#include "worker/sim/elements/bouc_wen.h"

#include <cmath>

namespace sprung::sim {

void BoucWen::StateDerivative(double x, double v, const double* state, double* dstate) const {
  const double z = state[0];
  const double az = std::abs(z);
  // n == 1 is the common case; it avoids two pow calls per evaluation.
  const double az_n1 = n_ == 1.0 ? 1.0 : std::pow(az, n_ - 1.0);  // |z|^(n-1)
  dstate[0] = a_ * v - beta_ * std::abs(v) * az_n1 * z - gamma_ * v * az_n1 * az;
}

double BoucWen::InternalRate() const {
  const double b = beta_ + std::abs(gamma_);
  if (b <= 0.0 || a_ <= 0.0) return 0.0;
  const double z_u = std::pow(a_ / b, 1.0 / n_);
  // d(z')/dz at |v| = 1 m/s and |z| = z_u, the largest it gets at that speed.
  return n_ * b * std::pow(z_u, n_ - 1.0);
}

}  // namespace sprung::sim
