// Constraints of an identification (problem.h OutputLimit): the value is the worker metric on
// the worst record, its penalty entry is weight x relative violation after the data entries,
// the data's fit error is untouched, and a binding limit holds the fitted model at its bound.
#include <algorithm>
#include <cmath>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/simulation.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// The linear quarter car (no hidden effect), its nominal fit only.
IdentificationProblem QuarterCar() {
  IdentificationProblem p = testing::QuarterCarProblem({});
  p.budget.generations = 0;
  p.budget.max_effects = 0;
  p.budget.lm_iterations = 40;
  return p;
}

OutputLimit TravelLimit(double bound, bool at_least = false) {
  OutputLimit limit;
  limit.metric.output = "susp_travel";
  limit.metric.kind = "max_abs";
  limit.bound = bound;
  limit.at_least = at_least;
  return limit;
}

PointResponse At(const IdentificationProblem& p, double ks, double cs) {
  absl::StatusOr<std::unique_ptr<Simulation>> sim =
      Simulation::Create(p, {p.model, p.parameters});
  EXPECT_TRUE(sim.ok()) << sim.status();
  InProcessEvaluator evaluator(1);
  Eigen::VectorXd x(2);
  x << ks, cs;
  absl::StatusOr<std::vector<PointResponse>> r = (*sim)->Run({x}, evaluator, {}, true);
  EXPECT_TRUE(r.ok()) << r.status();
  return (*r)[0];
}

TEST(ConstraintsTest, ValueIsTheRunsMaxAbsAndThePenaltyIsWeightTimesRelativeViolation) {
  IdentificationProblem free = QuarterCar();
  const PointResponse plain = At(free, 29300.0, 3000.0);
  ASSERT_TRUE(plain.ok) << plain.message;
  double max_travel = 0.0;
  for (const auto* w : {&plain.fit_outputs, &plain.validation_outputs}) {
    for (double v : (*w)[1]) max_travel = std::max(max_travel, std::abs(v));
  }
  for (const double bound : {0.5 * max_travel, 2.0 * max_travel}) {
    IdentificationProblem p = QuarterCar();
    p.constraints = {TravelLimit(bound)};
    p.constraints[0].weight = 7.0;
    const PointResponse r = At(p, 29300.0, 3000.0);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(r.limit_values.size(), 1u);
    // The metric sees the whole run, which the two windows cover.
    EXPECT_GE(r.limit_values[0], max_travel);
    EXPECT_LE(r.limit_values[0], 1.05 * max_travel);
    const double violation = std::max(0.0, r.limit_values[0] - bound);
    EXPECT_DOUBLE_EQ(r.limit_violations[0], violation);
    ASSERT_EQ(r.residual.size(), plain.residual.size() + 1);
    EXPECT_DOUBLE_EQ(r.residual[r.residual.size() - 1], 7.0 * violation / bound);
    // The data entries and the fit error are those without the constraint.
    EXPECT_EQ(r.residual.head(plain.residual.size()), plain.residual);
    EXPECT_EQ(r.fit_error, plain.fit_error);
  }
  // A lower limit counts from below.
  IdentificationProblem p = QuarterCar();
  p.constraints = {TravelLimit(3.0 * max_travel, /*at_least=*/true)};
  const PointResponse r = At(p, 29300.0, 3000.0);
  EXPECT_DOUBLE_EQ(r.limit_violations[0], 3.0 * max_travel - r.limit_values[0]);
}

TEST(ConstraintsTest, ABindingTravelLimitHoldsTheFittedModelAtTheBound) {
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> free = Identify(QuarterCar(), evaluator);
  ASSERT_TRUE(free.ok()) << free.status();
  IdentificationProblem p = QuarterCar();
  p.constraints = {TravelLimit(0.0)};
  p.constraints[0].bound = 0.85 * At(p, free->steps[0].fit.parameters[0].value,
                                     free->steps[0].fit.parameters[1].value)
                                      .limit_values[0];
  absl::StatusOr<IdentificationResult> held = Identify(p, evaluator);
  ASSERT_TRUE(held.ok()) << held.status();
  const FitSummary& fit = held->steps[0].fit;
  ASSERT_EQ(fit.constraints.size(), 1u);
  std::printf("free travel %.5f, bound %.5f, held %.5f, fit error %.4f -> %.4f\n",
              p.constraints[0].bound / 0.85, p.constraints[0].bound, fit.constraints[0].value,
              free->steps[0].fit.fit_error, fit.fit_error);
  EXPECT_LE(fit.constraints[0].value, 1.01 * p.constraints[0].bound);
  EXPECT_GE(fit.constraints[0].value, 0.95 * p.constraints[0].bound);  // binding, not slack
  EXPECT_GT(fit.fit_error, free->steps[0].fit.fit_error);
  ASSERT_FALSE(fit.warnings.empty());  // the penalty leaves it a little over, and says so
  EXPECT_NE(fit.warnings.back().find("constraint susp_travel max_abs violated"), std::string::npos)
      << fit.warnings.back();
}

TEST(ConstraintsTest, BadLimitsAreRefusedNamingTheField) {
  auto refused = [](OutputLimit limit, const std::string& field) {
    IdentificationProblem p = QuarterCar();
    p.constraints = {limit, TravelLimit(0.1)};
    const absl::Status s = ValidateProblem(p);
    EXPECT_TRUE(absl::IsInvalidArgument(s)) << s;
    EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
  };
  OutputLimit l = TravelLimit(0.1);
  l.metric.output = "mount_travel";
  refused(l, "constraints[0].metric.output: unknown output 'mount_travel'");
  l.metric.output = "susp_travle";
  refused(l, "constraints[0].metric.output: unknown output 'susp_travle' of model quarter_car "
             "(did you mean 'susp_travel'? known: ");
  l = TravelLimit(0.1);
  l.metric.kind = "biggest";
  refused(l, "constraints[0].metric.kind: unknown metric kind 'biggest'");
  l = TravelLimit(0.1);
  l.weight = -1.0;
  refused(l, "constraints[0].weight");
  l = TravelLimit(NAN);
  refused(l, "constraints[0].bound");
  refused(TravelLimit(0.2), "constraints[1].name: 'susp_travel max_abs' repeated");
}

}  // namespace
}  // namespace sprung::coordinator::identification
