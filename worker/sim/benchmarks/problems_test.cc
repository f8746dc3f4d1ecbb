#include "worker/sim/benchmarks/problems.h"

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

// Evaluates `name` at x and returns every output.
std::vector<double> Eval(const std::string& name, const std::vector<double>& x) {
  const BenchmarkProblem* p = FindBenchmarkProblem(name);
  EXPECT_NE(p, nullptr) << name;
  if (p == nullptr) return {};
  std::vector<double> out(p->outputs.size(), std::nan(""));
  p->evaluate(x, out);
  return out;
}

// x1 = first, x2..xn = rest, n = the problem's default dimension.
std::vector<double> Point(const std::string& name, double first, double rest) {
  std::vector<double> x(FindBenchmarkProblem(name)->default_dimension, rest);
  x[0] = first;
  return x;
}

TEST(BenchmarkProblems, EveryProblemHasAUniqueNameAndConsistentShape) {
  std::set<std::string> names;
  for (const BenchmarkProblem& p : BenchmarkProblems()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_LE(p.min_dimension, p.default_dimension) << p.name;
    EXPECT_LE(p.default_dimension, p.max_dimension) << p.name;
    EXPECT_FALSE(p.outputs.empty()) << p.name;
    ASSERT_TRUE(p.evaluate) << p.name;
    ASSERT_TRUE(p.variable_bounds) << p.name;
    for (int i = 0; i < p.default_dimension; ++i) {
      auto [lo, hi] = p.variable_bounds(i, p.default_dimension);
      EXPECT_LT(lo, hi) << p.name << " variable " << i;
    }
  }
  for (const char* name :
       {"zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz2", "rastrigin", "rosenbrock", "binh_korn"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
}

TEST(BenchmarkProblems, UnknownNameIsNotFound) { EXPECT_EQ(FindBenchmarkProblem("zdt5"), nullptr); }

TEST(BenchmarkProblems, DefaultDimensionsFollowTheLiterature) {
  EXPECT_EQ(FindBenchmarkProblem("zdt1")->default_dimension, 30);
  EXPECT_EQ(FindBenchmarkProblem("zdt2")->default_dimension, 30);
  EXPECT_EQ(FindBenchmarkProblem("zdt3")->default_dimension, 30);
  EXPECT_EQ(FindBenchmarkProblem("zdt4")->default_dimension, 10);
  EXPECT_EQ(FindBenchmarkProblem("zdt6")->default_dimension, 10);
  EXPECT_EQ(FindBenchmarkProblem("dtlz2")->default_dimension, 12);
  EXPECT_EQ(FindBenchmarkProblem("rastrigin")->default_dimension, 10);
  EXPECT_EQ(FindBenchmarkProblem("rosenbrock")->default_dimension, 10);
}

TEST(Zdt1, QuarterPointWithZeroTailIsOnTheFront) {
  const std::vector<double> f = Eval("zdt1", Point("zdt1", 0.25, 0.0));
  EXPECT_DOUBLE_EQ(f[0], 0.25);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
}

TEST(Zdt1, TailAwayFromZeroRaisesG) {
  // All x_i = 1 for i >= 2 gives g = 10, so f2 = 10 (1 - sqrt(0.25 / 10)).
  const std::vector<double> f = Eval("zdt1", Point("zdt1", 0.25, 1.0));
  EXPECT_NEAR(f[1], 10.0 * (1.0 - std::sqrt(0.025)), 1e-12);
}

TEST(ZdtFronts, PointsWithZeroTailLieOnEachTrueFront) {
  for (double x1 : {0.0, 0.1, 0.3, 0.5, 0.77, 1.0}) {
    EXPECT_NEAR(Eval("zdt1", Point("zdt1", x1, 0.0))[1], 1.0 - std::sqrt(x1), 1e-12);
    EXPECT_NEAR(Eval("zdt2", Point("zdt2", x1, 0.0))[1], 1.0 - x1 * x1, 1e-12);
    EXPECT_NEAR(Eval("zdt3", Point("zdt3", x1, 0.0))[1],
                1.0 - std::sqrt(x1) - x1 * std::sin(10.0 * std::numbers::pi * x1), 1e-12);
    EXPECT_NEAR(Eval("zdt4", Point("zdt4", x1, 0.0))[1], 1.0 - std::sqrt(x1), 1e-12);
    const std::vector<double> f6 = Eval("zdt6", Point("zdt6", x1, 0.0));
    EXPECT_NEAR(f6[1], 1.0 - f6[0] * f6[0], 1e-12);
    EXPECT_GE(f6[0], 0.2807753191 - 1e-9);
  }
}

TEST(Zdt4, HasPerVariableBounds) {
  const BenchmarkProblem* p = FindBenchmarkProblem("zdt4");
  EXPECT_EQ(p->variable_bounds(0, 10), std::make_pair(0.0, 1.0));
  EXPECT_EQ(p->variable_bounds(1, 10), std::make_pair(-5.0, 5.0));
  EXPECT_EQ(p->variable_bounds(9, 10), std::make_pair(-5.0, 5.0));
}

TEST(Zdt4, LocalFrontAtIntegerTailIsWorseThanTheGlobalOne) {
  // x_i = 1 is a local optimum of each Rastrigin-like term: g = 1 + 9 * 1 = 10 > 1.
  const std::vector<double> f = Eval("zdt4", Point("zdt4", 0.25, 1.0));
  EXPECT_NEAR(f[1], 10.0 * (1.0 - std::sqrt(0.025)), 1e-9);
}

TEST(Dtlz2, ObjectivesLieOnTheUnitSphereWhenDistanceVariablesAreHalf) {
  for (double a : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    for (double b : {0.0, 0.35, 1.0}) {
      std::vector<double> x(12, 0.5);
      x[0] = a;
      x[1] = b;
      const std::vector<double> f = Eval("dtlz2", x);
      ASSERT_EQ(f.size(), 3u);
      EXPECT_NEAR(f[0] * f[0] + f[1] * f[1] + f[2] * f[2], 1.0, 1e-12);
      for (double v : f) EXPECT_GE(v, -1e-15);
    }
  }
}

TEST(Dtlz2, DistanceVariablesOffHalfScaleTheRadiusByOnePlusG) {
  std::vector<double> x(12, 0.0);  // g = 10 * 0.25 = 2.5
  x[0] = 0.3;
  x[1] = 0.6;
  const std::vector<double> f = Eval("dtlz2", x);
  EXPECT_NEAR(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), 3.5, 1e-12);
}

TEST(Rastrigin, MinimumIsZeroAtTheOrigin) {
  EXPECT_NEAR(Eval("rastrigin", std::vector<double>(10, 0.0))[0], 0.0, 1e-12);
  EXPECT_GT(Eval("rastrigin", std::vector<double>(10, 0.5))[0], 1.0);
}

TEST(Rosenbrock, MinimumIsZeroAtOnes) {
  EXPECT_DOUBLE_EQ(Eval("rosenbrock", std::vector<double>(10, 1.0))[0], 0.0);
  // At the origin each of the 9 terms contributes (1 - 0)^2.
  EXPECT_DOUBLE_EQ(Eval("rosenbrock", std::vector<double>(10, 0.0))[0], 9.0);
}

TEST(BinhKorn, ParetoSetPointsAreFeasibleWithKnownObjectives) {
  const BenchmarkProblem* p = FindBenchmarkProblem("binh_korn");
  ASSERT_EQ(p->outputs, (std::vector<std::string>{"f1", "f2", "g1", "g2"}));
  // First branch x1 = x2 = t in [0, 3], second x2 = 3, x1 in [3, 5].
  for (auto [x1, x2] : {std::pair{0.0, 0.0}, {1.5, 1.5}, {3.0, 3.0}, {4.0, 3.0}, {5.0, 3.0}}) {
    const std::vector<double> f = Eval("binh_korn", {x1, x2});
    EXPECT_NEAR(f[0], 4 * x1 * x1 + 4 * x2 * x2, 1e-12);
    EXPECT_NEAR(f[1], (x1 - 5) * (x1 - 5) + (x2 - 5) * (x2 - 5), 1e-12);
    EXPECT_LE(f[2], 0.0);
    EXPECT_LE(f[3], 0.0);
  }
  // The front's extremes: (0, 50) and (136, 4).
  EXPECT_NEAR(Eval("binh_korn", {0.0, 0.0})[1], 50.0, 1e-12);
  EXPECT_NEAR(Eval("binh_korn", {5.0, 3.0})[0], 136.0, 1e-12);
}

TEST(BinhKorn, ConstraintsAreViolatedOutsideTheFeasibleRegion) {
  // (8, -3) is deep inside the excluded disc of g2 (and outside the bounds, which is fine).
  EXPECT_GT(Eval("binh_korn", {8.0, -3.0})[3], 0.0);
  // (-1, 3) lies outside the disc of g1.
  EXPECT_GT(Eval("binh_korn", {-1.0, 3.0})[2], 0.0);
}

}  // namespace
}  // namespace sprung::sim
