// Test problems for the Bayesian optimiser that worker/sim's benchmarks do not have (Branin,
// Hartmann-6, Gramacy's constrained toy), a loop that drives an Algorithm on a plain function,
// and the random-search baseline the optimisation tests are measured against. Header-only,
// for tests.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_TEST_PROBLEMS_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_TEST_PROBLEMS_H_

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "common/random.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/variables.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::bayesian_test {

// Fills objectives and violations of r for x; r.ok may be cleared to report a failure.
using Evaluator = std::function<void(const std::vector<double>& x, PointResult& r)>;

struct TestProblem {
  Problem problem;
  Evaluator evaluate;
};

// Branin-Hoo on [-5, 10] x [0, 15]: three global minima of 0.397887 (Dixon and Szego 1978).
inline double Branin(double x1, double x2) {
  using std::numbers::pi;
  const double b = 5.1 / (4.0 * pi * pi);
  const double c = 5.0 / pi;
  const double t = 1.0 / (8.0 * pi);
  const double u = x2 - b * x1 * x1 + c * x1 - 6.0;
  return u * u + 10.0 * (1.0 - t) * std::cos(x1) + 10.0;
}

inline TestProblem BraninProblem() {
  TestProblem p;
  p.problem.variables = {Variable{"x1", -5.0, 10.0, false, {}},
                         Variable{"x2", 0.0, 15.0, false, {}}};
  p.evaluate = [](const std::vector<double>& x, PointResult& r) {
    r.objectives = {Branin(x[0], x[1])};
  };
  return p;
}

// Hartmann-6 on [0, 1]^6: global minimum -3.32237 at (0.20169, 0.150011, 0.476874, 0.275332,
// 0.311652, 0.6573).
inline double Hartmann6(const std::vector<double>& x) {
  static constexpr double kAlpha[4] = {1.0, 1.2, 3.0, 3.2};
  static constexpr double kA[4][6] = {{10, 3, 17, 3.5, 1.7, 8},
                                      {0.05, 10, 17, 0.1, 8, 14},
                                      {3, 3.5, 1.7, 10, 17, 8},
                                      {17, 8, 0.05, 10, 0.1, 14}};
  static constexpr double kP[4][6] = {{1312, 1696, 5569, 124, 8283, 5886},
                                      {2329, 4135, 8307, 3736, 1004, 9991},
                                      {2348, 1451, 3522, 2883, 3047, 6650},
                                      {4047, 8828, 8732, 5743, 1091, 381}};
  double f = 0.0;
  for (int i = 0; i < 4; ++i) {
    double s = 0.0;
    for (int j = 0; j < 6; ++j) s += kA[i][j] * std::pow(x[j] - 1e-4 * kP[i][j], 2);
    f -= kAlpha[i] * std::exp(-s);
  }
  return f;
}

inline TestProblem Hartmann6Problem() {
  TestProblem p;
  for (int i = 0; i < 6; ++i) {
    p.problem.variables.push_back(Variable{"x" + std::to_string(i + 1), 0.0, 1.0, false, {}});
  }
  p.evaluate = [](const std::vector<double>& x, PointResult& r) { r.objectives = {Hartmann6(x)}; };
  return p;
}

// Gramacy et al. 2016 ("Modeling an augmented Lagrangian for blackbox constrained
// optimization", Technometrics 58): minimise x1 + x2 on [0, 1]^2 subject to
// 1.5 - x1 - 2 x2 - 0.5 sin(2 pi (x1^2 - 2 x2)) <= 0 and x1^2 + x2^2 - 1.5 <= 0. The
// unconstrained optimum (0, 0) is infeasible; the constrained one is 0.5998 near (0.1954,
// 0.4044), on a disconnected feasible region.
inline TestProblem GramacyProblem() {
  TestProblem p;
  p.problem.variables = {Variable{"x1", 0.0, 1.0, false, {}}, Variable{"x2", 0.0, 1.0, false, {}}};
  p.problem.num_constraints = 2;
  p.evaluate = [](const std::vector<double>& x, PointResult& r) {
    const double g1 = 1.5 - x[0] - 2.0 * x[1] -
                      0.5 * std::sin(2.0 * std::numbers::pi * (x[0] * x[0] - 2.0 * x[1]));
    const double g2 = x[0] * x[0] + x[1] * x[1] - 1.5;
    r.objectives = {x[0] + x[1]};
    r.violations = {std::max(0.0, g1), std::max(0.0, g2)};
  };
  return p;
}

inline PointResult EvaluateCandidate(const TestProblem& p, const CandidatePoint& c) {
  PointResult r;
  r.id = c.id;
  p.evaluate(c.x, r);
  return r;
}

// Runs `a` to Done(); returns every candidate asked.
inline std::vector<CandidatePoint> RunToDone(Algorithm& a, const TestProblem& p) {
  std::vector<CandidatePoint> asked;
  while (!a.Done()) {
    const std::vector<CandidatePoint> batch = a.Ask();
    std::vector<PointResult> results;
    for (const CandidatePoint& c : batch) results.push_back(EvaluateCandidate(p, c));
    EXPECT_TRUE(a.Tell(results).ok());
    asked.insert(asked.end(), batch.begin(), batch.end());
  }
  return asked;
}

// The best feasible objective of `evaluations` uniformly random points (+infinity if none is
// feasible).
inline double RandomSearchBest(const TestProblem& p, int evaluations, uint64_t seed) {
  Random rng(seed);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < evaluations; ++k) {
    PointResult r;
    p.evaluate(RandomPoint(p.problem.variables, rng), r);
    bool feasible = r.ok;
    for (double v : r.violations) feasible = feasible && v <= 0.0;
    if (feasible) best = std::min(best, r.objectives[0]);
  }
  return best;
}

}  // namespace sprung::coordinator::bayesian_test

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_TEST_PROBLEMS_H_
