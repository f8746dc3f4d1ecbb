// The frequency-domain fit (the log-PSD least squares of Zhao et al.'s cab suspension
// identification, docs/references.md, 001): the linear quarter car's ks and cs from the PSDs of
// body acceleration and suspension travel in 0.5-15 Hz, without phase.
// The measured and simulated runs share the road, so the PSDs differ by the model only (and
// the 1 % noise): the truth must come back within 5 %, from a start 30 % off.
#include <cmath>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

TEST(FrequencyDomainTest, LogPsdFitRecoversTheQuarterCarsStiffnessAndDampingWithin5Percent) {
  IdentificationProblem p = testing::QuarterCarProblem({});
  p.domain = FitDomain::kFrequency;
  p.f_low = 0.5;
  p.f_high = 15.0;
  p.budget.max_effects = 0;
  p.parameters[0].initial = 0.7 * 29300.0;
  p.parameters[1].initial = 1.3 * 3000.0;
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  const FitSummary& fit = r->steps[0].fit;
  ASSERT_EQ(fit.parameters.size(), 2u);
  std::printf("ks %.1f cs %.1f, log-PSD error %.4f (validation %.4f), n %d\n",
              fit.parameters[0].value, fit.parameters[1].value, fit.fit_error,
              fit.validation_error, fit.n);
  EXPECT_NEAR(fit.parameters[0].value, 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(fit.parameters[1].value, 3000.0, 0.05 * 3000.0);
  EXPECT_GT(fit.n, 0);
  // The fit is a log10-PSD error: at the truth it is the noise's, far below one decade.
  EXPECT_LT(fit.fit_error, 0.1);
}

TEST(FrequencyDomainTest, AWrongModelLeavesALargerLogPsdErrorThanTheRightOne) {
  IdentificationProblem p = testing::QuarterCarProblem({});
  p.domain = FitDomain::kFrequency;
  p.f_low = 0.5;
  p.f_high = 15.0;
  p.budget.max_effects = 0;
  p.budget.generations = 0;
  // Held far from the truth (bounds pinned): the error must show it.
  p.parameters[0] = {"ks", {}, 58000.0, 58001.0, 58000.0};
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> wrong = Identify(p, evaluator);
  ASSERT_TRUE(wrong.ok()) << wrong.status();
  p.parameters[0] = {"ks", {}, 29299.0, 29301.0, 29300.0};
  absl::StatusOr<IdentificationResult> right = Identify(p, evaluator);
  ASSERT_TRUE(right.ok()) << right.status();
  EXPECT_GT(wrong->steps[0].fit.fit_error, 3.0 * right->steps[0].fit.fit_error);
}

}  // namespace
}  // namespace sprung::coordinator::identification
