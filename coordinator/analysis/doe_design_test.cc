#include "coordinator/analysis/doe_design.h"

#include <algorithm>
#include <set>

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

FullFactorialOptions Seed003Options() {
  FullFactorialOptions options;
  options.factors = {{"K", 18000, 26000}, {"C", 418, 673}, {"M", 41, 81}};
  options.replicates = 2;
  options.blocks = 2;
  options.seed = 3;
  return options;
}

TEST(FullFactorial, InStandardOrderVariesTheFirstFactorFastest) {
  FullFactorialOptions options = Seed003Options();
  options.randomize = false;
  const Design design = FullFactorial(options).value();
  ASSERT_EQ(design.runs.size(), 16u);
  // Yates order of one replicate: K - + - + - + - +, C - - + + - - + +, M - - - - + + + +.
  for (int i = 0; i < 16; ++i) {
    const DesignRun& run = design.runs[i];
    EXPECT_EQ(run.standard_order, i + 1);
    EXPECT_EQ(run.run_order, i + 1);
    EXPECT_EQ(run.replicate, i / 8 + 1);
    EXPECT_EQ(run.block, i / 8 + 1);
    const int cell = i % 8;
    EXPECT_EQ(run.coded, (std::vector<double>{cell & 1 ? 1.0 : -1.0, cell & 2 ? 1.0 : -1.0,
                                              cell & 4 ? 1.0 : -1.0}));
    EXPECT_EQ(run.values[0], cell & 1 ? 26000 : 18000);
    EXPECT_EQ(run.values[2], cell & 4 ? 81 : 41);
  }
}

TEST(FullFactorial, RandomisesWithinBlocksReproduciblyForASeed) {
  const Design a = FullFactorial(Seed003Options()).value();
  const Design b = FullFactorial(Seed003Options()).value();
  FullFactorialOptions other = Seed003Options();
  other.seed = 4;
  const Design c = FullFactorial(other).value();
  std::vector<int> order_a, order_b, order_c;
  for (int i = 0; i < 16; ++i) {
    order_a.push_back(a.runs[i].standard_order);
    order_b.push_back(b.runs[i].standard_order);
    order_c.push_back(c.runs[i].standard_order);
    EXPECT_EQ(a.runs[i].run_order, i + 1);
    // Block 1 (replicate 1, standard orders 1..8) runs first, then block 2.
    EXPECT_EQ(a.runs[i].block, i < 8 ? 1 : 2);
    EXPECT_EQ((a.runs[i].standard_order - 1) / 8 + 1, a.runs[i].block);
  }
  EXPECT_EQ(order_a, order_b);
  EXPECT_NE(order_a, order_c);
  std::vector<int> sorted = order_a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 16; ++i) EXPECT_EQ(sorted[i], i + 1);  // a permutation
}

TEST(FullFactorial, WithThreeLevelsSpacesThemEvenly) {
  FullFactorialOptions options;
  options.factors = {{"ks", 10000, 30000, 3}, {"cs", 500, 1500, 2}};
  options.randomize = false;
  const Design design = FullFactorial(options).value();
  ASSERT_EQ(design.runs.size(), 6u);
  EXPECT_EQ(design.runs[1].values[0], 20000);
  EXPECT_EQ(design.runs[1].coded[0], 0.0);
  EXPECT_EQ(design.runs[2].values[0], 30000);
  EXPECT_EQ(design.runs[3].values[1], 1500);
}

TEST(FullFactorial, RefusesBlocksThatDoNotHoldWholeReplicates) {
  FullFactorialOptions options = Seed003Options();
  options.replicates = 3;
  absl::StatusOr<Design> design = FullFactorial(options);
  ASSERT_EQ(design.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(design.status().message().find("blocks"), std::string::npos);
  options = Seed003Options();
  options.factors[1].levels = 1;
  design = FullFactorial(options);
  ASSERT_EQ(design.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(design.status().message().find("factors[1].levels"), std::string::npos);
}

TEST(LatinHypercube, PutsExactlyOnePointInEveryBinOfEveryFactor) {
  LatinHypercubeOptions options;
  options.factors = {{"ks", 10000, 200000}, {"cs", 500, 10000}, {"mu", 30, 50}};
  options.points = 37;
  options.seed = 11;
  const Design design = LatinHypercube(options).value();
  ASSERT_EQ(design.runs.size(), 37u);
  for (std::size_t f = 0; f < options.factors.size(); ++f) {
    const DoeFactor& factor = options.factors[f];
    std::set<int> bins;
    for (const DesignRun& run : design.runs) {
      const double unit = (run.values[f] - factor.low) / (factor.high - factor.low);
      ASSERT_GE(unit, 0.0);
      ASSERT_LT(unit, 1.0);
      bins.insert(static_cast<int>(unit * options.points));
      EXPECT_NEAR(run.coded[f], 2 * unit - 1, 1e-12);
    }
    EXPECT_EQ(bins.size(), 37u) << factor.name;
  }
  // The same seed gives the same sample; another seed another.
  EXPECT_EQ(LatinHypercube(options).value().runs[5].values, design.runs[5].values);
  options.seed = 12;
  EXPECT_NE(LatinHypercube(options).value().runs[5].values, design.runs[5].values);
}

TEST(LatinHypercube, CentredPointsSitAtBinCentres) {
  LatinHypercubeOptions options;
  options.factors = {{"x", 0, 1}};
  options.points = 4;
  options.centered = true;
  std::vector<double> values;
  const Design design = LatinHypercube(options).value();
  for (const DesignRun& run : design.runs) values.push_back(run.values[0]);
  std::sort(values.begin(), values.end());
  EXPECT_EQ(values, (std::vector<double>{0.125, 0.375, 0.625, 0.875}));
}

}  // namespace
}  // namespace sprung::analysis
