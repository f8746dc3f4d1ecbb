// Deb, Thiele, Laumanns and Zitzler (2002), "Scalable multi-objective optimization test
// problems", CEC 2002. DTLZ2 with M = 3 objectives: x1, x2 are position variables, the last
// k = n - M + 1 are distance variables with g = sum (x_i - 0.5)^2. The front is the positive
// octant of the unit sphere, reached when every distance variable is 0.5. The default
// n = M + k - 1 = 12 uses the paper's k = 10.
#include <cmath>
#include <numbers>

#include "worker/sim/benchmarks/families.h"

namespace sprung::sim::benchmarks_internal {
namespace {

constexpr int kObjectives = 3;

void Dtlz2(std::span<const double> x, std::span<double> f) {
  const int n = static_cast<int>(x.size());
  const int m = kObjectives;
  double g = 0.0;
  for (int i = m - 1; i < n; ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  const double half_pi = std::numbers::pi / 2.0;
  // f_j = (1 + g) prod_{i < M-1-j} cos(x_i pi/2) * (j > 0 ? sin(x_{M-1-j} pi/2) : 1).
  for (int j = 0; j < m; ++j) {
    double v = 1.0 + g;
    for (int i = 0; i < m - 1 - j; ++i) v *= std::cos(x[i] * half_pi);
    if (j > 0) v *= std::sin(x[m - 1 - j] * half_pi);
    f[j] = v;
  }
}

}  // namespace

std::vector<BenchmarkProblem> DtlzProblems() {
  BenchmarkProblem p;
  p.name = "dtlz2";
  p.description =
      "DTLZ2, 3 objectives: front is the unit sphere f1^2 + f2^2 + f3^2 = 1 (positive octant) "
      "at x3..xn = 0.5; x in [0,1]^n; default n = 12 (k = 10 distance variables).";
  p.default_dimension = kObjectives + 10 - 1;
  p.min_dimension = kObjectives;
  p.max_dimension = 1000;
  p.lower = 0.0;
  p.upper = 1.0;
  p.outputs = {"f1", "f2", "f3"};
  p.evaluate = Dtlz2;
  p.variable_bounds = UniformBounds(0.0, 1.0);
  return {std::move(p)};
}

}  // namespace sprung::sim::benchmarks_internal
