#include "coordinator/analysis/topsis.h"

#include <cmath>

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

// Columns chosen so their norms are whole numbers: (3, 4, 0) has norm 5, (1, 2, 2) and
// (2, 1, 2) have norm 3. Criteria: benefit, cost, benefit; equal weights 1/3.
const Matrix kMatrix = {{3, 1, 2}, {4, 2, 1}, {0, 2, 2}};
const std::vector<TopsisCriterion> kCriteria = {
    {"a", CriterionSense::kBenefit}, {"b", CriterionSense::kCost}, {"c", CriterionSense::kBenefit}};

TEST(Topsis, ClosenessOfAHandWorkedThreeByThreeMatrix) {
  const TopsisResult result = Topsis(kMatrix, kCriteria, {}).value();
  // v = r / 3: rows (0.6, 1/3, 2/3) / 3, (0.8, 2/3, 1/3) / 3, (0, 2/3, 2/3) / 3.
  // Ideal (0.8, 1/3, 2/3) / 3, anti-ideal (0, 2/3, 1/3) / 3. Distances times 3:
  //   row 1: d+ = 0.2,                     d- = sqrt(0.36 + 1/9 + 1/9)
  //   row 2: d+ = sqrt(1/9 + 1/9),         d- = 0.8
  //   row 3: d+ = sqrt(0.64 + 1/9),        d- = 1/3
  const double d_plus[] = {0.2 / 3, std::sqrt(2.0 / 9) / 3, std::sqrt(0.64 + 1.0 / 9) / 3};
  const double d_minus[] = {std::sqrt(0.36 + 2.0 / 9) / 3, 0.8 / 3, 1.0 / 9};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(result.distance_to_ideal[i], d_plus[i], 1e-15) << i;
    EXPECT_NEAR(result.distance_to_anti_ideal[i], d_minus[i], 1e-15) << i;
    EXPECT_NEAR(result.closeness[i], d_minus[i] / (d_plus[i] + d_minus[i]), 1e-15) << i;
  }
  // Closeness 0.7924, 0.6287, 0.2774: row 1 best, row 3 worst.
  EXPECT_EQ(result.order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(result.rank, (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(result.ideal[0], 0.8 / 3, 1e-15);
  EXPECT_NEAR(result.anti_ideal[1], 2.0 / 9, 1e-15);
  for (double w : result.weights) EXPECT_DOUBLE_EQ(w, 1.0 / 3);
}

TEST(Topsis, TurningEveryCriterionAroundReversesTheRanking) {
  std::vector<TopsisCriterion> reversed = kCriteria;
  for (TopsisCriterion& c : reversed) {
    c.sense =
        c.sense == CriterionSense::kBenefit ? CriterionSense::kCost : CriterionSense::kBenefit;
  }
  const TopsisResult forward = Topsis(kMatrix, kCriteria, {}).value();
  const TopsisResult backward = Topsis(kMatrix, reversed, {}).value();
  // Swapping ideal and anti-ideal swaps d+ and d-, so C becomes 1 - C.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(backward.closeness[i], 1.0 - forward.closeness[i], 1e-15);
  }
  EXPECT_EQ(backward.order, (std::vector<int>{2, 1, 0}));
}

TEST(Topsis, GivenWeightsAreNormalisedAndShiftTheChoice) {
  std::vector<TopsisCriterion> criteria = kCriteria;
  criteria[0].weight = 0;  // ignore "a", where row 2 shone
  criteria[1].weight = 2;
  criteria[2].weight = 2;
  TopsisOptions options;
  options.weighting = TopsisWeighting::kGiven;
  const TopsisResult result = Topsis(kMatrix, criteria, options).value();
  EXPECT_EQ(result.weights, (std::vector<double>{0, 0.5, 0.5}));
  // Row 1 is at the ideal on both b and c: closeness 1.
  EXPECT_DOUBLE_EQ(result.closeness[0], 1.0);
  EXPECT_EQ(result.order[0], 0);
}

TEST(Topsis, EntropyWeightingUsesTheMatrixEntropy) {
  TopsisOptions options;
  options.weighting = TopsisWeighting::kEntropy;
  const TopsisResult result = Topsis(kMatrix, kCriteria, options).value();
  const std::vector<double> expected = EntropyWeights(kMatrix, {"a", "b", "c"}).value();
  EXPECT_EQ(result.weights, expected);
}

TEST(Topsis, AhpWeightingWarnsAboutInconsistentJudgements) {
  TopsisOptions options;
  options.weighting = TopsisWeighting::kAhp;
  options.ahp_pairwise = {{1, 1.0 / 9, 9}, {9, 1, 1.0 / 9}, {1.0 / 9, 9, 1}};  // a circle
  const TopsisResult result = Topsis(kMatrix, kCriteria, options).value();
  ASSERT_TRUE(result.ahp.has_value());
  EXPECT_GT(result.ahp->consistency_ratio, 0.1);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("consistency ratio"), std::string::npos);
}

TEST(Topsis, RefusesAnAllZeroOrNonFiniteColumnNamingTheCriterion) {
  absl::StatusOr<TopsisResult> zero = Topsis({{1, 0, 2}, {2, 0, 1}}, kCriteria, {});
  ASSERT_EQ(zero.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(zero.status().message().find("criterion b"), std::string::npos) << zero.status();
  absl::StatusOr<TopsisResult> nan = Topsis({{1, 1, NAN}, {2, 1, 1}}, kCriteria, {});
  ASSERT_EQ(nan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(nan.status().message().find("criterion c"), std::string::npos) << nan.status();
}

TEST(Topsis, RefusesMisshapenInputAndOptions) {
  EXPECT_EQ(Topsis({{1, 2}}, kCriteria, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Topsis({}, kCriteria, {}).status().code(), absl::StatusCode::kInvalidArgument);
  TopsisOptions options;
  options.weighting = TopsisWeighting::kAhp;
  options.ahp_pairwise = {{1, 2}, {0.5, 1}};
  absl::StatusOr<TopsisResult> result = Topsis(kMatrix, kCriteria, options);
  ASSERT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(result.status().message().find("ahp_pairwise"), std::string::npos);
}

}  // namespace
}  // namespace sprung::analysis
