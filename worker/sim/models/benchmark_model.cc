#include "worker/sim/models/benchmark_model.h"

#include "absl/strings/str_cat.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::sim {
namespace {

class BenchmarkTopology final : public StaticTopology {
 public:
  explicit BenchmarkTopology(const BenchmarkProblem& problem) : problem_(problem) {
    info_.name = problem.name;
    info_.description = problem.description;
    info_.dynamic = false;
    info_.parameters.push_back({kDimensionParameter, "", "number of variables (fixed per model)",
                                static_cast<double>(problem.default_dimension),
                                static_cast<double>(problem.min_dimension),
                                static_cast<double>(problem.max_dimension)});
    for (ParameterInfo& p : Variables(problem.default_dimension)) {
      info_.parameters.push_back(std::move(p));
    }
    for (const std::string& out : problem.outputs) {
      // Constraint outputs are named g*, feasible when <= 0 (the benchmarks' convention).
      const bool constraint = !out.empty() && out[0] == 'g';
      info_.outputs.push_back(
          {out, "", constraint ? "constraint value, feasible when <= 0" : "objective value"});
    }
  }

  const ModelInfo& info() const override { return info_; }
  int min_dimension() const override { return problem_.min_dimension; }
  int max_dimension() const override { return problem_.max_dimension; }

  std::vector<ParameterInfo> Variables(int n) const override {
    std::vector<ParameterInfo> vars;
    for (int i = 0; i < n; ++i) {
      std::pair<double, double> bounds = problem_.variable_bounds
                                             ? problem_.variable_bounds(i, n)
                                             : std::pair(problem_.lower, problem_.upper);
      vars.push_back({absl::StrCat("x", i + 1), "", absl::StrCat("decision variable ", i + 1),
                      0.5 * (bounds.first + bounds.second), bounds.first, bounds.second});
    }
    return vars;
  }

  void Evaluate(std::span<const double> x, std::span<double> out) const override {
    problem_.evaluate(x, out);
  }

 private:
  const BenchmarkProblem& problem_;
  ModelInfo info_;
};

}  // namespace

std::vector<std::unique_ptr<StaticTopology>> MakeBenchmarkTopologies() {
  std::vector<std::unique_ptr<StaticTopology>> out;
  for (const BenchmarkProblem& p : BenchmarkProblems()) {
    out.push_back(std::make_unique<BenchmarkTopology>(p));
  }
  return out;
}

}  // namespace sprung::sim
