// Benchmark problems with known optima and fronts, exposed as static models so optimisers can
// be validated through the same request path as vehicle models: ZDT1-4, ZDT6, DTLZ2,
// Rastrigin, Rosenbrock and a constrained problem. Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SIM_BENCHMARKS_PROBLEMS_H_
#define SPRUNG_WORKER_SIM_BENCHMARKS_PROBLEMS_H_

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace sprung::sim {

struct BenchmarkProblem {
  std::string name;         // "zdt1", ...
  std::string description;
  int default_dimension;    // number of variables x1..xN unless the model sets "n"
  int min_dimension;
  int max_dimension;
  double lower;             // bounds of every variable (ZDT4 and Rastrigin differ per var:
  double upper;             // see VariableBounds)
  std::vector<std::string> outputs;  // objective and constraint names, e.g. {"f1", "f2"}
  // Writes one value per output for variables x (x.size() == dimension).
  std::function<void(std::span<const double> x, std::span<double> out)> evaluate;
  // Bounds of variable i (0-based) for dimension n; defaults to [lower, upper].
  std::function<std::pair<double, double>(int i, int n)> variable_bounds;
};

const std::vector<BenchmarkProblem>& BenchmarkProblems();

// nullptr when unknown.
const BenchmarkProblem* FindBenchmarkProblem(const std::string& name);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_BENCHMARKS_PROBLEMS_H_
