// Binh and Korn (1997), "MOBES: a multiobjective evolution strategy for constrained
// optimization problems". Two objectives, two constraints, x1 in [0, 5], x2 in [0, 3]:
//   f1 = 4 x1^2 + 4 x2^2            g1 = (x1 - 5)^2 + x2^2 - 25        <= 0
//   f2 = (x1 - 5)^2 + (x2 - 5)^2    g2 = 7.7 - (x1 - 8)^2 - (x2 + 3)^2 <= 0
// The Pareto set is x1 = x2 in [0, 3] followed by x2 = 3, x1 in [3, 5]; both constraints are
// satisfied (inactive) along it, so f2 = (sqrt(f1)/sqrt(8) - 5)^2 * 2 on the first part.
#include "worker/sim/benchmarks/families.h"

namespace sprung::sim::benchmarks_internal {

std::vector<BenchmarkProblem> ConstrainedProblems() {
  BenchmarkProblem p;
  p.name = "binh_korn";
  p.description =
      "Binh-Korn: minimise f1 = 4x1^2 + 4x2^2, f2 = (x1-5)^2 + (x2-5)^2 subject to "
      "g1 = (x1-5)^2 + x2^2 - 25 <= 0 and g2 = 7.7 - (x1-8)^2 - (x2+3)^2 <= 0 "
      "(g <= 0 feasible); x1 in [0,5], x2 in [0,3]; front x1 = x2 in [0,3], then x2 = 3.";
  p.default_dimension = 2;
  p.min_dimension = 2;
  p.max_dimension = 2;
  p.lower = 0.0;
  p.upper = 5.0;
  p.outputs = {"f1", "f2", "g1", "g2"};
  p.evaluate = [](std::span<const double> x, std::span<double> f) {
    const double a = x[0] - 5.0;
    f[0] = 4.0 * x[0] * x[0] + 4.0 * x[1] * x[1];
    f[1] = a * a + (x[1] - 5.0) * (x[1] - 5.0);
    f[2] = a * a + x[1] * x[1] - 25.0;
    f[3] = 7.7 - (x[0] - 8.0) * (x[0] - 8.0) - (x[1] + 3.0) * (x[1] + 3.0);
  };
  p.variable_bounds = [](int i, int) {
    return i == 0 ? std::pair<double, double>(0.0, 5.0) : std::pair<double, double>(0.0, 3.0);
  };
  return {std::move(p)};
}

}  // namespace sprung::sim::benchmarks_internal
