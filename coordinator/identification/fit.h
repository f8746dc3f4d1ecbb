// The fitting pieces of the identification engine (identify.h): the MIGA global search over an
// objective's box (objective.h) and the full Levenberg-Marquardt fit of a model under test with
// its summary. For this folder's engine only; thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_FIT_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_FIT_H_

#include <memory>
#include <string>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/objective.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

// MIGA over the objective's free box; returns the better of its best point and `start`.
absl::StatusOr<Eigen::VectorXd> GlobalSearch(Objective& objective, const Eigen::VectorXd& start,
                                             const FitBudget& budget);

// n ln(RSS / n) + k ln n.
double Bic(double cost, int n, int k);

// A model fitted with every parameter free.
struct FitOutcome {
  std::unique_ptr<Simulation> sim;
  Eigen::VectorXd x;
  FitSummary summary;
  PointResponse response;  // with series
  double cost = 0.0;       // least-squares cost at x (data and constraint penalties)
  int evaluations = 0;
};

// Refines all parameters of `model` from `start` (after a global search when `global`);
// `step` and `what` ("nominal", "refit bump_stop") label the evaluations.
absl::StatusOr<FitOutcome> FitAll(const IdentificationProblem& problem, ModelUnderTest model,
                                  const Eigen::VectorXd& start, bool global, int iterations,
                                  Evaluator& evaluator, const RunControl& control, int step,
                                  const std::string& what);

// The parameters' initial values (the middle of the box where none is given).
Eigen::VectorXd StartValues(const ModelUnderTest& model);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_FIT_H_
