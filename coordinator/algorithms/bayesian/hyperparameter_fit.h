// Type-II maximum likelihood for the Gaussian process's hyperparameters: L-BFGS (NLopt's
// LD_LBFGS) on the analytic gradient of the log marginal likelihood, from several starts, inside
// box bounds on theta = [log l_1 .. log l_d, log s2, log noise]. The bounds assume inputs in the
// unit box and standardised targets:
//
//   length scales    l in [0.01, 20]: below a hundredth of the box the model would chase single
//                    points; above 20 an input is irrelevant anyway.
//   signal variance  s2 in [0.05, 20] around the targets' unit variance.
//   noise variance   in [1e-6, 1]: the floor (a noise sd of 0.1 % of the targets' sd) keeps the
//                    covariance factorisable with duplicate or near-duplicate points, at the
//                    price of interpolating deterministic simulations to about 1e-3 sd.
//
// Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERPARAMETER_FIT_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERPARAMETER_FIT_H_

#include <vector>

#include "Eigen/Core"
#include "common/random.h"

namespace sprung::coordinator {

struct HyperparameterBounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

// The bounds above for d inputs.
HyperparameterBounds DefaultHyperparameterBounds(int d);

// The start used when there is no previous optimum: length scales 0.5, s2 = 1, noise 1e-4.
Eigen::VectorXd DefaultTheta(int d);

// A random start: log-uniform length scales in [0.05, 2], s2 in [0.3, 3] and noise in
// [1e-6, 1e-2], the region where fits of standardised data end up. Uses 2 + d draws of rng.
Eigen::VectorXd RandomTheta(int d, Random& rng);

// The theta of largest log marginal likelihood reached from any of `starts` (each clamped into
// `bounds`) with at most `max_evaluations` likelihood evaluations per start. Starts whose
// likelihood cannot be evaluated are skipped; if none can, returns the first start (clamped).
// Ties keep the earlier start, so the result depends only on the inputs.
// REQUIRES: !starts.empty(); x.rows() == y.size() >= 1; sizes consistent with x.cols().
Eigen::VectorXd FitHyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   const std::vector<Eigen::VectorXd>& starts,
                                   const HyperparameterBounds& bounds, int max_evaluations);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERPARAMETER_FIT_H_
