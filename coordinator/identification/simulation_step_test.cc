// The fits' RK4 step (docs/identification.md, "Simulation step"): the automatic step (a quarter
// of the sample interval, at most 5e-4 s) must simulate the nonlinear quarter car on its
// measured road within 1e-5 of a reference at a 25 times finer step (the record's noise is
// 1e-2), the step set in the budget must be the one used, and the error must fall with RK4's
// order between the two.
#include <cmath>
#include <memory>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/simulation.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// The fit window's simulated outputs of the quarter car with the library's bump stop at
// `max_step` (0: automatic).
std::vector<std::vector<double>> Outputs(double max_step) {
  IdentificationProblem p = testing::QuarterCarProblem({});
  p.budget.max_step = max_step;
  ModelUnderTest model{p.model, p.parameters};
  std::vector<double> values = {29300.0, 3000.0};
  for (const Effect& e : BuildLibrary(p.sites, MotionScales{}, p.sites.damping_parameter)) {
    if (e.name == "bump_stop") {
      ApplyEffect(e, p.sites, p.sites.damping_parameter, &model.model, &model.parameters, &values);
    }
  }
  absl::StatusOr<std::unique_ptr<Simulation>> sim = Simulation::Create(p, model);
  EXPECT_TRUE(sim.ok()) << sim.status();
  if (!sim.ok()) return {};
  // A stop 4 mm from the ride position, so the 15 mm RMS road drives it into contact often.
  const std::vector<FitParameter>& params = (*sim)->model().parameters;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == "bump_stop.gap") values[i] = 0.004;
  }
  InProcessEvaluator evaluator(1);
  absl::StatusOr<std::vector<PointResponse>> r = (*sim)->Run(
      {Eigen::Map<Eigen::VectorXd>(values.data(), values.size())}, evaluator, {}, true);
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok() || !(*r)[0].ok) return {};
  return (*r)[0].fit_outputs;
}

// The largest RMS difference over the outputs, relative to each output's RMS.
double RelativeRmsDifference(const std::vector<std::vector<double>>& a,
                             const std::vector<std::vector<double>>& b) {
  double worst = 0.0;
  for (std::size_t o = 0; o < a.size(); ++o) {
    double d = 0.0, s = 0.0;
    for (std::size_t k = 0; k < a[o].size(); ++k) {
      d += (a[o][k] - b[o][k]) * (a[o][k] - b[o][k]);
      s += b[o][k] * b[o][k];
    }
    worst = std::max(worst, std::sqrt(d / s));
  }
  return worst;
}

TEST(SimulationStepTest, TheAutomaticStepIsWithin1e5OfAFineReferenceAndConvergesAtRk4sOrder) {
  const auto reference = Outputs(2e-5);
  const auto automatic = Outputs(0.0);  // 100 Hz record: 5e-4 s
  const auto fine = Outputs(1e-4);
  ASSERT_FALSE(reference.empty());
  ASSERT_EQ(automatic.size(), reference.size());
  ASSERT_EQ(fine.size(), reference.size());
  const double automatic_error = RelativeRmsDifference(automatic, reference);
  const double fine_error = RelativeRmsDifference(fine, reference);
  std::printf("RMS difference from the 2e-5 s reference: automatic %.3g, 1e-4 s %.3g\n",
              automatic_error, fine_error);
  EXPECT_LT(automatic_error, 1e-5);  // the record's noise is 1e-2
  // RK4 on a record whose steps land on its samples keeps (about) its order: five times the
  // step gives at least 5^3 times the error (it was first order, 5.7 times, when a step
  // ending a rounding error before a sample took the next segment's slope).
  EXPECT_GT(automatic_error, 125.0 * fine_error);
}

}  // namespace
}  // namespace sprung::coordinator::identification
