// Test helpers: drive an Algorithm against a worker/sim benchmark problem in-process.
// Outputs named "f*" are objectives, "g*" are constraints in g <= 0 form (violation
// max(0, g)). Header-only so the library itself does not depend on worker/sim.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_TEST_UTIL_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_TEST_UTIL_H_

#include <algorithm>
#include <string>
#include <vector>

#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/hypervolume.h"
#include "common/random.h"
#include "gtest/gtest.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::coordinator::test_util {

struct Benchmark {
  const sim::BenchmarkProblem* source = nullptr;
  Problem problem;
};

inline Benchmark MakeBenchmark(const std::string& name, int dimension = 0) {
  Benchmark b;
  b.source = sim::FindBenchmarkProblem(name);
  EXPECT_NE(b.source, nullptr) << name;
  if (b.source == nullptr) return b;
  const int n = dimension > 0 ? dimension : b.source->default_dimension;
  for (int i = 0; i < n; ++i) {
    const auto [lo, hi] = b.source->variable_bounds(i, n);
    b.problem.variables.push_back(Variable{"x" + std::to_string(i + 1), lo, hi, false, {}});
  }
  b.problem.num_objectives = 0;
  for (const std::string& out : b.source->outputs) {
    if (out[0] == 'f') ++b.problem.num_objectives;
    if (out[0] == 'g') ++b.problem.num_constraints;
  }
  return b;
}

inline PointResult Evaluate(const Benchmark& b, const CandidatePoint& c) {
  std::vector<double> out(b.source->outputs.size());
  b.source->evaluate(c.x, out);
  PointResult r;
  r.id = c.id;
  for (size_t k = 0; k < out.size(); ++k) {
    if (b.source->outputs[k][0] == 'f') r.objectives.push_back(out[k]);
    if (b.source->outputs[k][0] == 'g') r.violations.push_back(std::max(0.0, out[k]));
  }
  return r;
}

inline std::vector<PointResult> EvaluateAll(const Benchmark& b,
                                            const std::vector<CandidatePoint>& batch) {
  std::vector<PointResult> results;
  for (const CandidatePoint& c : batch) results.push_back(Evaluate(b, c));
  return results;
}

// Fisher-Yates with our own PRNG, so the shuffled orders are the same everywhere.
template <typename T>
void Shuffle(std::vector<T>& v, Random& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.UniformInt(i)]);
}

// Runs until Done() or `max_generations` more Tells; returns every candidate asked. When
// `shuffle` is non-null the results of each batch are told in a shuffled order.
inline std::vector<CandidatePoint> RunStudy(Algorithm& a, const Benchmark& b,
                                            int max_generations = 1 << 30,
                                            Random* shuffle = nullptr) {
  std::vector<CandidatePoint> asked;
  for (int g = 0; g < max_generations && !a.Done(); ++g) {
    const std::vector<CandidatePoint> batch = a.Ask();
    std::vector<PointResult> results = EvaluateAll(b, batch);
    if (shuffle != nullptr) Shuffle(results, *shuffle);
    EXPECT_TRUE(a.Tell(results).ok());
    asked.insert(asked.end(), batch.begin(), batch.end());
  }
  return asked;
}

inline double FrontHypervolume(const Algorithm& a, const std::vector<double>& reference) {
  std::vector<std::vector<double>> points;
  for (const FrontMember& m : a.Front()) points.push_back(m.objectives);
  const absl::StatusOr<double> hv = Hypervolume(points, reference);
  EXPECT_TRUE(hv.ok()) << hv.status();
  return hv.value_or(0.0);
}

}  // namespace sprung::coordinator::test_util

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_TEST_UTIL_H_
