#include "coordinator/algorithms/bayesian/acquisition.h"

#include <cmath>
#include <numbers>

#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

// h(z) = phi(z) + z Phi(z) in long double (64-bit mantissa): at z = -25 the cancellation costs
// three digits of nineteen, leaving a reference far more accurate than a double.
double LogHLongDouble(double z) {
  const long double zl = z;
  const long double pdf =
      std::exp(-0.5L * zl * zl) / std::sqrt(2.0L * std::numbers::pi_v<long double>);
  const long double cdf = 0.5L * std::erfc(-zl / std::sqrt(2.0L));
  return static_cast<double>(std::log(pdf + zl * cdf));
}

TEST(LogExpectedImprovement, EqualsLogOfClosedFormEiWhereEiIsRepresentable) {
  for (double z = -8.0; z <= 8.0; z += 0.25) {
    for (double sd : {1e-3, 1.0, 250.0}) {
      const double best = 3.0;
      const double mean = best - z * sd;
      const double ei = ExpectedImprovement(mean, sd, best);
      ASSERT_GT(ei, 0.0);
      EXPECT_NEAR(LogExpectedImprovement(mean, sd, best), std::log(ei), 1e-10) << z << " " << sd;
    }
  }
}

TEST(LogExpectedImprovement, AsymptoticBranchMatchesLongDoubleReference) {
  for (double z : {-10.0, -10.5, -12.0, -15.0, -20.0, -25.0}) {
    EXPECT_NEAR(LogH(z), LogHLongDouble(z), 1e-12 * std::abs(LogHLongDouble(z))) << z;
  }
}

TEST(LogExpectedImprovement, IsFiniteAndStrictlyIncreasingForZDownToMinus40) {
  double previous = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4500; ++i) {
    const double z = -40.0 + 0.01 * i;
    const double v = LogH(z);
    ASSERT_TRUE(std::isfinite(v)) << z;
    ASSERT_GT(v, previous) << z;
    previous = v;
  }
  // The closed form has underflowed long before -40; the log form has not.
  EXPECT_EQ(ExpectedImprovement(40.0, 1.0, 0.0), 0.0);
  EXPECT_TRUE(std::isfinite(LogExpectedImprovement(40.0, 1.0, 0.0)));
  // The two branches meet at z = -10 without a visible step.
  EXPECT_NEAR(LogH(-10.0 + 1e-9), LogH(-10.0 - 1e-9), 1e-7);
}

TEST(LogExpectedImprovement, WithoutUncertaintyIsTheLogOfThePlainImprovement) {
  EXPECT_DOUBLE_EQ(LogExpectedImprovement(1.0, 0.0, 3.0), std::log(2.0));
  EXPECT_EQ(LogExpectedImprovement(3.0, 0.0, 1.0), -std::numeric_limits<double>::infinity());
}

TEST(LogNormalCdf, MatchesErfcAndStaysAccurateInTheFarTail) {
  for (double z = -19.0; z <= 5.0; z += 0.5) {
    EXPECT_NEAR(LogNormalCdf(z), std::log(0.5 * std::erfc(-z / std::sqrt(2.0))), 1e-12) << z;
  }
  for (double z : {-20.0, -25.0, -30.0}) {
    const long double ref =
        std::log(0.5L * std::erfc(-static_cast<long double>(z) / std::sqrt(2.0L)));
    EXPECT_NEAR(LogNormalCdf(z), static_cast<double>(ref),
                1e-12 * std::abs(static_cast<double>(ref)));
  }
  EXPECT_TRUE(std::isfinite(LogNormalCdf(-100.0)));
}

TEST(LogProbabilityOfFeasibility, IsHalfAtTheBoundaryAndOneWhenCertainlyFeasible) {
  EXPECT_NEAR(LogProbabilityOfFeasibility(0.0, 2.0), std::log(0.5), 1e-15);
  EXPECT_EQ(LogProbabilityOfFeasibility(-1.0, 0.0), 0.0);
  EXPECT_EQ(LogProbabilityOfFeasibility(1.0, 0.0), -std::numeric_limits<double>::infinity());
  EXPECT_LT(LogProbabilityOfFeasibility(3.0, 1.0), LogProbabilityOfFeasibility(1.0, 1.0));
}

}  // namespace
}  // namespace sprung::coordinator
