// Bounded Levenberg-Marquardt least squares on a residual function that evaluates a whole
// batch of points at once (the finite-difference Jacobian's n points, then three trial steps
// with different damping), so that a pool of workers runs each batch in parallel.
//
// Minimises cost(x) = |r(x)|^2 over lower <= x <= upper: steps solve
// (J^T J + lambda diag(J^T J)) dx = -J^T r (Marquardt's scaling), projected onto the bounds.
// Forward differences of relative step `fd_step` (backward at an upper bound).
// Then the uncertainty: sigma^2 = cost / (m - n), Cov = sigma^2 (J^T J)^+ at the solution.
// Deterministic; single-threaded apart from what `residuals` does.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_LEVENBERG_MARQUARDT_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_LEVENBERG_MARQUARDT_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"

namespace sprung::coordinator::identification {

// Residual vectors of a batch of points; std::nullopt for a point that failed (treated as
// infinitely bad). An error aborts the fit (e.g. CANCELLED).
using BatchResiduals = std::function<absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>>(
    const std::vector<Eigen::VectorXd>&)>;

struct LmOptions {
  int max_iterations = 50;
  double cost_tolerance = 1e-9;  // stop when the relative cost decrease is below this
  double step_tolerance = 1e-9;  // or the relative step is
  double fd_step = 1e-6;         // relative; absolute floor 1e-6 of the bound range
  double initial_lambda = 1e-3;
  // false: skip the final Jacobian and the uncertainty (screening needs only the cost).
  bool uncertainty = true;
};

struct LmResult {
  Eigen::VectorXd x;
  Eigen::VectorXd residual;
  double cost = 0.0;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  std::string stop_reason;
  Eigen::MatrixXd jacobian;     // at x
  Eigen::MatrixXd covariance;   // sigma^2 (J^T J)^+
  Eigen::VectorXd std_error;    // sqrt(diag(covariance))
  Eigen::MatrixXd correlation;
  double condition = 0.0;       // of J^T J with unit-scaled columns
  std::vector<std::string> warnings;  // identifiability (names from `names`)
};

// REQUIRES: x0, lower, upper of one size n >= 1, lower <= x0 <= upper. `names` (size n) label
// the warnings. FAILED_PRECONDITION when the starting point itself fails.
absl::StatusOr<LmResult> LevenbergMarquardt(const BatchResiduals& residuals,
                                            const Eigen::VectorXd& x0,
                                            const Eigen::VectorXd& lower,
                                            const Eigen::VectorXd& upper,
                                            const std::vector<std::string>& names,
                                            const LmOptions& options);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_LEVENBERG_MARQUARDT_H_
