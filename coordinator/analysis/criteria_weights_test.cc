#include "coordinator/analysis/criteria_weights.h"

#include <cmath>

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

// Two alternatives, so E_j = -(p ln p + q ln q) / ln 2: column a splits 1:1 (E = 1, no
// information), column b 1:0 (E = 0), column c 1:3.
TEST(EntropyWeights, MatchAHandComputedTwoRowMatrix) {
  const std::vector<double> w = EntropyWeights({{5, 7, 1}, {5, 0, 3}}, {"a", "b", "c"}).value();
  const double e_c = -(0.25 * std::log(0.25) + 0.75 * std::log(0.75)) / std::log(2.0);
  const double total = 0.0 + 1.0 + (1.0 - e_c);
  EXPECT_NEAR(w[0], 0.0, 1e-15);
  EXPECT_NEAR(w[1], 1.0 / total, 1e-15);
  EXPECT_NEAR(w[2], (1.0 - e_c) / total, 1e-15);
}

TEST(EntropyWeights, RefuseNegativeValuesAndZeroColumnsNamingTheCriterion) {
  absl::StatusOr<std::vector<double>> negative = EntropyWeights({{1, -1}, {2, 3}}, {"x", "y"});
  ASSERT_EQ(negative.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(negative.status().message().find("criterion y"), std::string::npos);
  absl::StatusOr<std::vector<double>> zero = EntropyWeights({{0, 1}, {0, 3}}, {"x", "y"});
  ASSERT_EQ(zero.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(zero.status().message().find("criterion x"), std::string::npos);
  EXPECT_FALSE(EntropyWeights({{1, 2}}, {"x", "y"}).ok());          // one alternative
  EXPECT_FALSE(EntropyWeights({{1, 2}, {1, 2}}, {"x", "y"}).ok());  // nothing varies
}

// A consistent matrix a_ij = w_i / w_j has w as its eigenvector and lambda_max = n.
TEST(AhpWeights, OfAConsistentMatrixRecoverTheRatiosWithZeroInconsistency) {
  const AhpResult result = AhpWeights({{1, 2, 4}, {0.5, 1, 2}, {0.25, 0.5, 1}}).value();
  EXPECT_NEAR(result.weights[0], 4.0 / 7, 1e-14);
  EXPECT_NEAR(result.weights[1], 2.0 / 7, 1e-14);
  EXPECT_NEAR(result.weights[2], 1.0 / 7, 1e-14);
  EXPECT_NEAR(result.lambda_max, 3.0, 1e-13);
  EXPECT_NEAR(result.consistency_ratio, 0.0, 1e-13);
  EXPECT_TRUE(result.consistent());
}

// The textbook 3 x 3 (a12 = 3, a13 = 5, a23 = 3). For a 3 x 3 reciprocal matrix the
// characteristic polynomial gives lambda_max = 1 + g + 1 / g with g = (a12 a23 / a13)^(1/3);
// the weights 0.637, 0.258, 0.105 and CR 0.033 are the values printed in AHP tutorials.
TEST(AhpWeights, OfSaatysTextbookMatrixMatchTheClosedFormEigenvalue) {
  const Matrix a = {{1, 3, 5}, {1.0 / 3, 1, 3}, {1.0 / 5, 1.0 / 3, 1}};
  const AhpResult result = AhpWeights(a).value();
  const double g = std::cbrt(3.0 * 3.0 / 5.0);
  EXPECT_NEAR(result.lambda_max, 1 + g + 1 / g, 1e-12);
  EXPECT_NEAR(result.consistency_index, (1 + g + 1 / g - 3) / 2, 1e-12);
  EXPECT_NEAR(result.consistency_ratio, (1 + g + 1 / g - 3) / 2 / 0.58, 1e-12);
  EXPECT_NEAR(result.consistency_ratio, 0.0332, 5e-5);
  EXPECT_NEAR(result.weights[0], 0.6370, 5e-5);
  EXPECT_NEAR(result.weights[1], 0.2583, 5e-5);
  EXPECT_NEAR(result.weights[2], 0.1047, 5e-5);
  // And w is an eigenvector: (A w)_i = lambda w_i.
  for (int i = 0; i < 3; ++i) {
    double aw = 0;
    for (int j = 0; j < 3; ++j) aw += a[i][j] * result.weights[j];
    EXPECT_NEAR(aw, result.lambda_max * result.weights[i], 1e-13);
  }
}

TEST(AhpWeights, RefuseANonReciprocalMatrixNamingTheEntry) {
  absl::StatusOr<AhpResult> result = AhpWeights({{1, 3}, {0.5, 1}});
  ASSERT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(result.status().message().find("(2,1)"), std::string::npos) << result.status();
  EXPECT_FALSE(AhpWeights({{2}}).ok());
  EXPECT_FALSE(AhpWeights({{1, -1}, {-1, 1}}).ok());
}

}  // namespace
}  // namespace sprung::analysis
