#include "worker/sim/benchmarks/problems.h"

#include <utility>

#include "worker/sim/benchmarks/families.h"

namespace sprung::sim {

const std::vector<BenchmarkProblem>& BenchmarkProblems() {
  // Built once on first use (thread-safe static initialisation), never mutated afterwards.
  static const std::vector<BenchmarkProblem>* const problems = [] {
    auto* all = new std::vector<BenchmarkProblem>();
    for (auto family :
         {benchmarks_internal::ZdtProblems, benchmarks_internal::DtlzProblems,
          benchmarks_internal::SingleObjectiveProblems, benchmarks_internal::ConstrainedProblems}) {
      for (BenchmarkProblem& p : family()) all->push_back(std::move(p));
    }
    return all;
  }();
  return *problems;
}

const BenchmarkProblem* FindBenchmarkProblem(const std::string& name) {
  for (const BenchmarkProblem& p : BenchmarkProblems()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace sprung::sim
