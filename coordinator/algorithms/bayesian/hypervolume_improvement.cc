#include "coordinator/algorithms/bayesian/hypervolume_improvement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coordinator/algorithms/hypervolume.h"

namespace sprung::coordinator {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

// E[(c - Y)^+] for Y ~ N(mean, sd^2).
double ExpectedShortfall(double c, double mean, double sd) {
  if (c == -std::numeric_limits<double>::infinity()) return 0.0;
  if (!(sd > 0.0)) return std::max(c - mean, 0.0);
  const double u = (c - mean) / sd;
  return (c - mean) * 0.5 * std::erfc(-u * kInvSqrt2) + sd * kInvSqrt2Pi * std::exp(-0.5 * u * u);
}

bool WeaklyDominates(const std::vector<double>& a, const std::vector<double>& b) {
  for (size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
  }
  return true;
}

}  // namespace

double ExpectedHypervolumeImprovement2D(const std::vector<std::vector<double>>& front,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& mean,
                                        const std::vector<double>& sd) {
  std::vector<std::vector<double>> points;
  for (const std::vector<double>& p : front) {
    if (p[0] < reference[0] && p[1] < reference[1]) points.push_back(p);
  }
  std::sort(points.begin(), points.end());
  // Keep the staircase: f1 increasing, f2 strictly decreasing.
  std::vector<std::vector<double>> stairs;
  for (const std::vector<double>& p : points) {
    if (stairs.empty() || p[1] < stairs.back()[1]) stairs.push_back(p);
  }
  double ehvi = 0.0;
  double a = -std::numeric_limits<double>::infinity();
  double c = reference[1];
  for (size_t i = 0; i <= stairs.size(); ++i) {
    const double b = i < stairs.size() ? stairs[i][0] : reference[0];
    if (b > a) {
      ehvi += (ExpectedShortfall(b, mean[0], sd[0]) - ExpectedShortfall(a, mean[0], sd[0])) *
              ExpectedShortfall(c, mean[1], sd[1]);
    }
    if (i < stairs.size()) {
      a = stairs[i][0];
      c = stairs[i][1];
    }
  }
  return std::max(ehvi, 0.0);
}

double HypervolumeImprovement(const std::vector<std::vector<double>>& front,
                              const std::vector<double>& reference, const std::vector<double>& y) {
  const size_t m = reference.size();
  double box = 1.0;
  for (size_t j = 0; j < m; ++j) {
    if (!(y[j] < reference[j])) return 0.0;
    box *= reference[j] - y[j];
  }
  std::vector<std::vector<double>> clipped;
  for (const std::vector<double>& p : front) {
    if (WeaklyDominates(p, y)) return 0.0;
    std::vector<double> q(m);
    bool inside = true;
    for (size_t j = 0; j < m; ++j) {
      q[j] = std::max(p[j], y[j]);
      if (!(q[j] < reference[j])) inside = false;
    }
    if (inside) clipped.push_back(std::move(q));
  }
  if (clipped.empty()) return box;
  const double covered =
      m == 2 ? Hypervolume2D(clipped, reference) : Hypervolume(clipped, reference).value_or(0.0);
  return std::max(box - covered, 0.0);
}

double MonteCarloHypervolumeImprovement(const std::vector<std::vector<double>>& front,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& mean,
                                        const std::vector<double>& sd,
                                        const std::vector<std::vector<double>>& standard_normals) {
  std::vector<double> y(mean.size());
  double sum = 0.0;
  for (const std::vector<double>& e : standard_normals) {
    for (size_t j = 0; j < y.size(); ++j) y[j] = mean[j] + sd[j] * e[j];
    sum += HypervolumeImprovement(front, reference, y);
  }
  return sum / static_cast<double>(standard_normals.size());
}

}  // namespace sprung::coordinator
