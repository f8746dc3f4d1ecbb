#include "coordinator/algorithms/bayesian/latin_hypercube.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {

std::vector<std::vector<double>> LatinHypercube(int n, int d, Random& rng) {
  std::vector<std::vector<double>> points(n, std::vector<double>(d));
  std::vector<int> strata(n);
  for (int i = 0; i < d; ++i) {
    std::iota(strata.begin(), strata.end(), 0);
    for (int k = n; k > 1; --k) {
      std::swap(strata[k - 1], strata[rng.UniformInt(static_cast<uint64_t>(k))]);
    }
    for (int k = 0; k < n; ++k) {
      points[k][i] = (static_cast<double>(strata[k]) + rng.UniformReal()) / static_cast<double>(n);
    }
  }
  return points;
}

std::vector<std::vector<double>> LatinHypercubeDesign(const std::vector<Variable>& variables, int n,
                                                      Random& rng) {
  std::vector<std::vector<double>> points =
      LatinHypercube(n, static_cast<int>(variables.size()), rng);
  for (std::vector<double>& p : points) {
    for (size_t i = 0; i < variables.size(); ++i) {
      const Variable& v = variables[i];
      const double u = p[i];
      if (!v.levels.empty()) {
        const size_t count = v.levels.size();
        p[i] = v.levels[std::min(count - 1, static_cast<size_t>(u * static_cast<double>(count)))];
      } else if (v.integer) {
        const double first = std::ceil(v.lower);
        const double count = std::floor(v.upper) - first + 1.0;
        p[i] = first + std::min(count - 1.0, std::floor(u * count));
      } else {
        p[i] = RepairValue(v, v.lower + u * (v.upper - v.lower));
      }
    }
  }
  return points;
}

}  // namespace sprung::coordinator
