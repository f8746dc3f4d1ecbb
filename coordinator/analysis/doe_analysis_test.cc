#include "coordinator/analysis/doe_analysis.h"

#include <cmath>

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

// A 2^2 in standard order: y = 10, 14, 12, 20 at (A, B) = (-,-), (+,-), (-,+), (+,+).
// By hand: mean 14; effect A = 17 - 11 = 6, B = 16 - 12 = 4, AB = 15 - 13 = 2; SST = 56;
// SS = 4 (effect / 2)^2: A 36, B 16, AB 4.
DoeData TwoByTwo() {
  DoeData data;
  data.factor_names = {"A", "B"};
  data.factors = {{100, 5}, {200, 5}, {100, 7}, {200, 7}};
  data.response = {10, 14, 12, 20};
  return data;
}

TEST(AnalyzeDoe, SaturatedTwoByTwoGivesTheHandEffectsAndNoErrorEstimate) {
  const DoeFit fit = AnalyzeDoe(TwoByTwo(), {}).value();
  ASSERT_EQ(fit.terms.size(), 3u);
  EXPECT_EQ(fit.terms[2].name, "A*B");
  EXPECT_NEAR(fit.constant.coefficient, 14, 1e-12);
  EXPECT_NEAR(fit.terms[0].effect, 6, 1e-12);
  EXPECT_NEAR(fit.terms[1].effect, 4, 1e-12);
  EXPECT_NEAR(fit.terms[2].effect, 2, 1e-12);
  EXPECT_EQ(fit.df_error, 0);
  EXPECT_TRUE(std::isnan(fit.terms[0].se));
  EXPECT_TRUE(std::isnan(fit.terms[0].p));
  EXPECT_TRUE(std::isnan(fit.press));  // every leverage is 1
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
  // Without an error term the Pareto ranks |effect|.
  EXPECT_EQ(fit.pareto, (std::vector<int>{0, 1, 2}));
  // The coding maps the natural levels to -1 and +1.
  EXPECT_EQ(fit.coding[0].low, 100);
  EXPECT_EQ(fit.coding[1].high, 7);
  EXPECT_NEAR(fit.Predict({1, 1}), 20, 1e-12);
  EXPECT_NEAR(fit.Predict({0, 0}), 14, 1e-12);
}

// Main effects only: AB's 4 becomes the residual, 1 df, so MSE = 4, S = 2 and
// SE(coef) = sqrt(4 / 4) = 1; t_A = 3. With one df, t is Cauchy: P(|T| > 3) =
// 1 - 2 atan(3) / pi, and F = t^2 = 9 has the same p.
TEST(AnalyzeDoe, MainEffectsModelOfTwoByTwoHasHandComputedTests) {
  DoeAnalysisOptions options;
  options.max_order = 1;
  const DoeFit fit = AnalyzeDoe(TwoByTwo(), options).value();
  ASSERT_EQ(fit.terms.size(), 2u);
  EXPECT_EQ(fit.df_error, 1);
  EXPECT_NEAR(fit.sse, 4, 1e-12);
  EXPECT_NEAR(fit.s, 2, 1e-12);
  EXPECT_NEAR(fit.r_squared, 52.0 / 56, 1e-12);
  EXPECT_NEAR(fit.adj_r_squared, 1 - 4 / (56.0 / 3), 1e-12);
  EXPECT_NEAR(fit.terms[0].se, 1, 1e-12);
  EXPECT_NEAR(fit.terms[0].t, 3, 1e-12);
  const double p = 1 - 2 * std::atan(3.0) / M_PI;
  EXPECT_NEAR(fit.terms[0].p, p, 1e-12);
  ASSERT_EQ(fit.anova[1].source, "A");
  EXPECT_NEAR(fit.anova[1].f, 9, 1e-12);
  EXPECT_NEAR(fit.anova[1].p, p, 1e-12);
  EXPECT_NEAR(fit.anova[0].seq_ss, 52, 1e-12);  // Main Effects
  for (double h : fit.leverages) EXPECT_NEAR(h, 0.75, 1e-12);
  // PRESS with h = 3/4: residuals are +-1, deleted residuals +-4.
  EXPECT_NEAR(fit.press, 64, 1e-10);
  EXPECT_NEAR(fit.residuals[0], 1, 1e-12);  // 10 - (14 - 3 - 2)
}

// Unbalanced data: sequential and adjusted SS differ, and the adjusted SS of a term is the
// rise in SSE when it is dropped.
TEST(AnalyzeDoe, AdjustedSumOfSquaresIsTheExtraSumOfSquares) {
  DoeData data = TwoByTwo();
  data.factors.push_back({200, 7});
  data.response.push_back(17);
  data.factors.push_back({100, 5});
  data.response.push_back(9);
  DoeAnalysisOptions full;
  full.max_order = 1;
  const DoeFit fit = AnalyzeDoe(data, full).value();
  DoeAnalysisOptions without_b;
  without_b.terms = {{"A"}};
  const DoeFit reduced = AnalyzeDoe(data, without_b).value();
  ASSERT_EQ(fit.anova[2].source, "B");
  EXPECT_NEAR(fit.anova[2].adj_ss, reduced.sse - fit.sse, 1e-10);
  EXPECT_GT(std::abs(fit.anova[1].seq_ss - fit.anova[1].adj_ss), 1e-6);
}

TEST(AnalyzeDoe, RefusesAliasedTermsNamingThem) {
  DoeData data = TwoByTwo();
  data.factor_names.push_back("C");
  for (auto& row : data.factors) row.push_back(row[0] == 100 ? 1 : 2);  // C = A
  DoeAnalysisOptions options;
  options.max_order = 1;
  absl::StatusOr<DoeFit> fit = AnalyzeDoe(data, options);
  ASSERT_EQ(fit.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(fit.status().message().find("C is aliased"), std::string::npos) << fit.status();
}

TEST(AnalyzeDoe, RefusesUnknownTermsAndConstantFactors) {
  DoeAnalysisOptions options;
  options.terms = {{"A"}, {"Z"}};
  absl::StatusOr<DoeFit> fit = AnalyzeDoe(TwoByTwo(), options);
  ASSERT_EQ(fit.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(fit.status().message().find("terms[1]: unknown factor 'Z' (known: "), std::string::npos);
  DoeData data = TwoByTwo();
  for (auto& row : data.factors) row[1] = 5;
  fit = AnalyzeDoe(data, {});
  ASSERT_EQ(fit.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(fit.status().message().find("factor B"), std::string::npos);
}

}  // namespace
}  // namespace sprung::analysis
