#include "coordinator/algorithms/real_operators.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {
namespace {

// Parents closer than this are treated as equal: the spread factor would divide by ~0.
constexpr double kMinParentGap = 1e-14;

// The spread factor beta_q for a child on the side whose bound is `room` parent-gaps away,
// from the SBX distribution truncated so the child stays within that bound.
double SpreadFactor(double u, double room, double eta) {
  const double beta = 1.0 + 2.0 * room;
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  const double exponent = 1.0 / (eta + 1.0);
  if (u <= 1.0 / alpha) return std::pow(u * alpha, exponent);
  return std::pow(1.0 / (2.0 - u * alpha), exponent);
}

}  // namespace

void SimulatedBinaryCrossover(const std::vector<Variable>& variables, double probability,
                              double eta, Random& rng, std::vector<double>& a,
                              std::vector<double>& b) {
  if (!rng.Bernoulli(probability)) return;
  for (size_t i = 0; i < variables.size(); ++i) {
    const double lo = EffectiveLower(variables[i]);
    const double hi = EffectiveUpper(variables[i]);
    // One draw per variable whatever happens, so the stream does not depend on which
    // variables happen to coincide.
    const bool cross = rng.UniformReal() <= 0.5;
    const double u = rng.UniformReal();
    const bool swap = rng.UniformReal() <= 0.5;
    if (!cross || std::fabs(a[i] - b[i]) <= kMinParentGap || !(hi > lo)) continue;
    const double y1 = std::min(a[i], b[i]);
    const double y2 = std::max(a[i], b[i]);
    const double gap = y2 - y1;
    const double beta_low = SpreadFactor(u, (y1 - lo) / gap, eta);
    const double beta_high = SpreadFactor(u, (hi - y2) / gap, eta);
    double c1 = std::clamp(0.5 * ((y1 + y2) - beta_low * gap), lo, hi);
    double c2 = std::clamp(0.5 * ((y1 + y2) + beta_high * gap), lo, hi);
    if (swap) std::swap(c1, c2);
    a[i] = c1;
    b[i] = c2;
  }
}

void PolynomialMutation(const std::vector<Variable>& variables, double probability, double eta,
                        Random& rng, std::vector<double>& x) {
  const double exponent = 1.0 / (eta + 1.0);
  for (size_t i = 0; i < variables.size(); ++i) {
    if (!rng.Bernoulli(probability)) continue;
    const double lo = EffectiveLower(variables[i]);
    const double hi = EffectiveUpper(variables[i]);
    const double u = rng.UniformReal();
    if (!(hi > lo)) continue;
    const double range = hi - lo;
    const double delta_low = (x[i] - lo) / range;
    const double delta_high = (hi - x[i]) / range;
    double delta_q;
    // The two branches perturb downwards and upwards; the distance to the bound on that side
    // caps the perturbation so the child never needs clipping (clipping would pile mass on
    // the bound).
    if (u < 0.5) {
      const double v = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - delta_low, eta + 1.0);
      delta_q = std::pow(v, exponent) - 1.0;
    } else {
      const double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - delta_high, eta + 1.0);
      delta_q = 1.0 - std::pow(v, exponent);
    }
    x[i] = std::clamp(x[i] + delta_q * range, lo, hi);
  }
}

}  // namespace sprung::coordinator
