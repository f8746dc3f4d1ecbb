#include "coordinator/algorithms/bayesian/latin_hypercube.h"

#include <map>
#include <set>

#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

TEST(LatinHypercube, EveryStratumOfEveryCoordinateHoldsExactlyOnePoint) {
  Random rng(4);
  const int n = 17;
  const std::vector<std::vector<double>> points = LatinHypercube(n, 5, rng);
  ASSERT_EQ(points.size(), static_cast<size_t>(n));
  for (int i = 0; i < 5; ++i) {
    std::set<int> strata;
    for (const std::vector<double>& p : points) {
      ASSERT_GE(p[i], 0.0);
      ASSERT_LT(p[i], 1.0);
      strata.insert(static_cast<int>(p[i] * n));
    }
    EXPECT_EQ(strata.size(), static_cast<size_t>(n)) << "coordinate " << i;
  }
}

TEST(LatinHypercube, SameSeedSameDesign) {
  Random a(9);
  Random b(9);
  EXPECT_EQ(LatinHypercube(6, 3, a), LatinHypercube(6, 3, b));
}

TEST(LatinHypercubeDesign, StratifiesIntegerAndLevelValuesEvenly) {
  const std::vector<Variable> variables{Variable{"k", 1.0, 4.0, true, {}},
                                        Variable{"level", 0.0, 100.0, false, {0.0, 1.0, 100.0}},
                                        Variable{"c", -2.0, 2.0, false, {}}};
  Random rng(1);
  std::map<double, int> k_counts;
  std::map<double, int> level_counts;
  for (const std::vector<double>& x : LatinHypercubeDesign(variables, 12, rng)) {
    ++k_counts[x[0]];
    ++level_counts[x[1]];
    EXPECT_GE(x[2], -2.0);
    EXPECT_LE(x[2], 2.0);
  }
  // 12 strata over 4 whole numbers and over 3 levels (not in proportion to the gaps 1 and 99).
  EXPECT_EQ(k_counts, (std::map<double, int>{{1.0, 3}, {2.0, 3}, {3.0, 3}, {4.0, 3}}));
  EXPECT_EQ(level_counts, (std::map<double, int>{{0.0, 4}, {1.0, 4}, {100.0, 4}}));
}

}  // namespace
}  // namespace sprung::coordinator
