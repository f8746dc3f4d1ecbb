// Internal to worker/sim/benchmarks: each file contributes one family of problems to the
// registry in problems.cc. Not part of the public API; include problems.h instead.
#ifndef SPRUNG_WORKER_SIM_BENCHMARKS_FAMILIES_H_
#define SPRUNG_WORKER_SIM_BENCHMARKS_FAMILIES_H_

#include <vector>

#include "worker/sim/benchmarks/problems.h"

namespace sprung::sim::benchmarks_internal {

// zdt1, zdt2, zdt3, zdt4, zdt6 (zdt.cc).
std::vector<BenchmarkProblem> ZdtProblems();
// dtlz2 with three objectives (dtlz.cc).
std::vector<BenchmarkProblem> DtlzProblems();
// rastrigin, rosenbrock (single_objective.cc).
std::vector<BenchmarkProblem> SingleObjectiveProblems();
// binh_korn (constrained.cc).
std::vector<BenchmarkProblem> ConstrainedProblems();

// Bounds callback returning [lower, upper] for every variable.
inline std::function<std::pair<double, double>(int, int)> UniformBounds(double lower,
                                                                        double upper) {
  return [lower, upper](int, int) { return std::pair<double, double>(lower, upper); };
}

}  // namespace sprung::sim::benchmarks_internal

#endif  // SPRUNG_WORKER_SIM_BENCHMARKS_FAMILIES_H_
