// Single-objective yardsticks, both with minimum 0: Rastrigin (highly multimodal, minimum at
// x = 0) and Rosenbrock (a curved valley, minimum at x = 1). Rosenbrock's box [-5, 10] is the
// one in Surjanovic and Bingham's Virtual Library of Simulation Experiments; the narrower
// [-2.048, 2.048] of De Jong's F2 also contains the optimum but makes the problem easier.
#include <cmath>
#include <numbers>

#include "worker/sim/benchmarks/families.h"

namespace sprung::sim::benchmarks_internal {

std::vector<BenchmarkProblem> SingleObjectiveProblems() {
  BenchmarkProblem rastrigin;
  rastrigin.name = "rastrigin";
  rastrigin.description =
      "Rastrigin: f = 10 n + sum(x_i^2 - 10 cos(2 pi x_i)), x in [-5.12, 5.12]^n, "
      "minimum f = 0 at x = 0.";
  rastrigin.default_dimension = 10;
  rastrigin.min_dimension = 1;
  rastrigin.max_dimension = 1000;
  rastrigin.lower = -5.12;
  rastrigin.upper = 5.12;
  rastrigin.outputs = {"f"};
  rastrigin.evaluate = [](std::span<const double> x, std::span<double> f) {
    double v = 10.0 * static_cast<double>(x.size());
    for (double xi : x) v += xi * xi - 10.0 * std::cos(2.0 * std::numbers::pi * xi);
    f[0] = v;
  };
  rastrigin.variable_bounds = UniformBounds(-5.12, 5.12);

  BenchmarkProblem rosenbrock;
  rosenbrock.name = "rosenbrock";
  rosenbrock.description =
      "Rosenbrock: f = sum_{i<n} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, x in [-5, 10]^n, "
      "minimum f = 0 at x = 1.";
  rosenbrock.default_dimension = 10;
  rosenbrock.min_dimension = 2;
  rosenbrock.max_dimension = 1000;
  rosenbrock.lower = -5.0;
  rosenbrock.upper = 10.0;
  rosenbrock.outputs = {"f"};
  rosenbrock.evaluate = [](std::span<const double> x, std::span<double> f) {
    double v = 0.0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      const double a = x[i + 1] - x[i] * x[i];
      const double b = 1.0 - x[i];
      v += 100.0 * a * a + b * b;
    }
    f[0] = v;
  };
  rosenbrock.variable_bounds = UniformBounds(-5.0, 10.0);
  return {std::move(rastrigin), std::move(rosenbrock)};
}

}  // namespace sprung::sim::benchmarks_internal
