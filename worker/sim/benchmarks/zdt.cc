// Zitzler, Deb and Thiele (2000), "Comparison of multiobjective evolutionary algorithms:
// empirical results", Evolutionary Computation 8(2). Every problem is f1(x1), f2 = g h(f1, g);
// the true Pareto front is g = 1, reached when x2..xn take their optimal value (0 for all but
// ZDT4, whose optimum is also 0 inside [-5, 5]).
#include <cmath>
#include <numbers>

#include "worker/sim/benchmarks/families.h"

namespace sprung::sim::benchmarks_internal {
namespace {

using std::numbers::pi;

double SumTail(std::span<const double> x) {
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
  return s;
}

// g of ZDT1-3: 1 + 9 / (n - 1) sum_{i>=2} x_i.
double GLinear(std::span<const double> x) {
  return 1.0 + 9.0 * SumTail(x) / static_cast<double>(x.size() - 1);
}

BenchmarkProblem Zdt(std::string name, std::string description, int dimension,
                     std::function<void(std::span<const double>, std::span<double>)> f) {
  BenchmarkProblem p;
  p.name = std::move(name);
  p.description = std::move(description);
  p.default_dimension = dimension;
  p.min_dimension = 2;
  p.max_dimension = 1000;
  p.lower = 0.0;
  p.upper = 1.0;
  p.outputs = {"f1", "f2"};
  p.evaluate = std::move(f);
  p.variable_bounds = UniformBounds(0.0, 1.0);
  return p;
}

}  // namespace

std::vector<BenchmarkProblem> ZdtProblems() {
  std::vector<BenchmarkProblem> out;
  out.push_back(Zdt("zdt1",
                    "ZDT1: convex front f2 = 1 - sqrt(f1), x in [0,1]^n, optimum x2..xn = 0. "
                    "Hypervolume of the front w.r.t. (11, 11) is 120 + 2/3.",
                    30, [](std::span<const double> x, std::span<double> f) {
                      const double g = GLinear(x);
                      f[0] = x[0];
                      f[1] = g * (1.0 - std::sqrt(x[0] / g));
                    }));
  out.push_back(Zdt("zdt2", "ZDT2: concave front f2 = 1 - f1^2, x in [0,1]^n, optimum x2..xn = 0.",
                    30, [](std::span<const double> x, std::span<double> f) {
                      const double g = GLinear(x);
                      const double r = x[0] / g;
                      f[0] = x[0];
                      f[1] = g * (1.0 - r * r);
                    }));
  out.push_back(Zdt("zdt3",
                    "ZDT3: disconnected front f2 = 1 - sqrt(f1) - f1 sin(10 pi f1) (its "
                    "non-dominated parts), x in [0,1]^n, optimum x2..xn = 0.",
                    30, [](std::span<const double> x, std::span<double> f) {
                      const double g = GLinear(x);
                      const double r = x[0] / g;
                      f[0] = x[0];
                      f[1] = g * (1.0 - std::sqrt(r) - r * std::sin(10.0 * pi * x[0]));
                    }));
  BenchmarkProblem zdt4 =
      Zdt("zdt4",
          "ZDT4: multimodal (21^9 local fronts), x1 in [0,1], x2..xn in [-5,5], "
          "g = 1 + 10 (n-1) + sum(x_i^2 - 10 cos(4 pi x_i)); front f2 = 1 - sqrt(f1) at "
          "x2..xn = 0.",
          10, [](std::span<const double> x, std::span<double> f) {
            double g = 1.0 + 10.0 * static_cast<double>(x.size() - 1);
            for (std::size_t i = 1; i < x.size(); ++i) {
              g += x[i] * x[i] - 10.0 * std::cos(4.0 * pi * x[i]);
            }
            f[0] = x[0];
            f[1] = g * (1.0 - std::sqrt(x[0] / g));
          });
  // The common bounds are those of x2..xn; x1 alone is [0, 1].
  zdt4.lower = -5.0;
  zdt4.upper = 5.0;
  zdt4.variable_bounds = [](int i, int) {
    return i == 0 ? std::pair<double, double>(0.0, 1.0) : std::pair<double, double>(-5.0, 5.0);
  };
  out.push_back(std::move(zdt4));
  out.push_back(Zdt(
      "zdt6",
      "ZDT6: non-uniform concave front f2 = 1 - f1^2 with f1 = 1 - exp(-4 x1) "
      "sin^6(6 pi x1) in [0.2808, 1], g = 1 + 9 (sum x2..xn / (n-1))^0.25, "
      "optimum x2..xn = 0.",
      10, [](std::span<const double> x, std::span<double> f) {
        const double s = std::pow(std::sin(6.0 * pi * x[0]), 6);
        const double f1 = 1.0 - std::exp(-4.0 * x[0]) * s;
        const double g = 1.0 + 9.0 * std::pow(SumTail(x) / static_cast<double>(x.size() - 1), 0.25);
        const double r = f1 / g;
        f[0] = f1;
        f[1] = g * (1.0 - r * r);
      }));
  return out;
}

}  // namespace sprung::sim::benchmarks_internal
