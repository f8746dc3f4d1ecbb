#include "coordinator/algorithms/bayesian/acquisition.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sprung::coordinator {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kLogSqrt2Pi = 0.91893853320467274178;  // log(2 pi) / 2
constexpr double kTiny = 1e-300;
constexpr double kInf = std::numeric_limits<double>::infinity();

double NormalPdf(double z) { return std::exp(-0.5 * z * z - kLogSqrt2Pi); }
double NormalCdf(double z) { return 0.5 * std::erfc(-z * kInvSqrt2); }

// sum_{k>=0} (-1)^k c_k / z^(2k), with c_0 = 1 and c_k = c_{k-1} (2k + offset); stops when a
// term no longer changes the sum or starts to grow (the series is asymptotic).
double AsymptoticSeries(double z, int offset) {
  const double inv_z2 = 1.0 / (z * z);
  double sum = 1.0;
  double term = 1.0;
  for (int k = 1; k < 60; ++k) {
    const double next = -term * static_cast<double>(2 * k + offset) * inv_z2;
    if (std::abs(next) >= std::abs(term) || std::abs(next) < 1e-17 * std::abs(sum)) break;
    term = next;
    sum += term;
  }
  return sum;
}

}  // namespace

double LogH(double z) {
  if (z > -10.0) return std::log(NormalPdf(z) + z * NormalCdf(z));
  // phi(z) + z Phi(z) with Phi(z) = phi(z)/|z| (1 - 1/z^2 + 3/z^4 - 15/z^6 ...): the leading
  // terms cancel, leaving phi(z)/z^2 (1 - 3/z^2 + 15/z^4 - ...), coefficients (2k+1)!!.
  return -0.5 * z * z - kLogSqrt2Pi - 2.0 * std::log(-z) + std::log(AsymptoticSeries(z, 1));
}

double LogExpectedImprovement(double mean, double sd, double best) {
  const double gap = best - mean;
  if (!(sd > kTiny) || !(std::abs(gap) / sd < 1e300)) {
    return gap > 0.0 ? std::log(gap) : -kInf;
  }
  return std::log(sd) + LogH(gap / sd);
}

double ExpectedImprovement(double mean, double sd, double best) {
  const double gap = best - mean;
  if (!(sd > 0.0)) return std::max(gap, 0.0);
  const double z = gap / sd;
  return gap * NormalCdf(z) + sd * NormalPdf(z);
}

double LogNormalCdf(double z) {
  if (z > -20.0) return std::log(NormalCdf(z));
  // Phi(z) = phi(z)/|z| (1 - 1/z^2 + 3/z^4 - ...), coefficients (2k-1)!!.
  return -0.5 * z * z - kLogSqrt2Pi - std::log(-z) + std::log(AsymptoticSeries(z, -1));
}

double LogProbabilityOfFeasibility(double mean, double sd) {
  if (!(sd > kTiny) || !(std::abs(mean) / sd < 1e300)) return mean <= 0.0 ? 0.0 : -kInf;
  return LogNormalCdf(-mean / sd);
}

}  // namespace sprung::coordinator
