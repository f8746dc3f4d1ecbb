#include "worker/sim/elements/damper_law.h"

#include <algorithm>
#include <cmath>

namespace sprung::sim {
namespace {

// Speeds at which the power law is linearised / its slope bounded (see the header).
constexpr double kSecantSpeed = 0.1;  // m/s
constexpr double kMaxSpeed = 2.0;     // m/s

}  // namespace

double DamperLaw::Force(double v) const {
  const double s = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
  const double power = cp == 0.0 ? 0.0 : cp * (1.0 + eta * s) * std::pow(std::abs(v), n) * s;
  return scale * (c * v + power);
}

double DamperLaw::Velocity(double force) const {
  const double f = force / scale;
  if (f == 0.0) return 0.0;
  const double s = f > 0.0 ? 1.0 : -1.0;
  const double target = std::abs(f);
  const double a = cp * (1.0 + eta * s);  // power-law coefficient on this side, >= 0
  if (a == 0.0) return s * target / c;
  if (n == 1.0) return s * target / (c + a);
  // Solve h(u) = c u + a u^n - target = 0 for the speed u = |v| >= 0. h is increasing, h(0) < 0
  // and each term alone reaching `target` bounds u from above, so [0, hi] brackets the root.
  double lo = 0.0;
  double hi = std::min(target / c, std::pow(target / a, 1.0 / n));
  double u = hi;
  for (int iter = 0; iter < 100; ++iter) {
    const double h = c * u + a * std::pow(u, n) - target;
    if (h > 0.0)
      hi = u;
    else
      lo = u;
    const double slope = c + a * n * std::pow(u, n - 1.0);
    double next = u - h / slope;
    // Newton leaves the bracket on the concave side (n < 1, near 0): bisect instead.
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-15 * std::max(u, 1e-300) || hi - lo <= 1e-15 * hi) {
      u = next;
      break;
    }
    u = next;
  }
  return s * u;
}

double DamperLaw::LinearDamping() const {
  if (n == 1.0) return scale * (c + cp);
  // Mean of the two sides' secants, cp (1 +- eta) v^(n-1): the eta terms cancel.
  return scale * (c + cp * std::pow(kSecantSpeed, n - 1.0));
}

double DamperLaw::MinSlope() const {
  const double a = cp * (1.0 - std::abs(eta));  // the softer side
  if (n == 1.0) return scale * (c + a);
  // The power-law slope a n u^(n-1) is smallest at u = 0 for n > 1 and at kMaxSpeed for n < 1.
  const double power = n > 1.0 ? 0.0 : a * n * std::pow(kMaxSpeed, n - 1.0);
  return scale * (c + power);
}

}  // namespace sprung::sim
