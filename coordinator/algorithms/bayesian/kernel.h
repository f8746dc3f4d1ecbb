// The Matern 5/2 covariance with automatic relevance determination (one length scale per input;
// Rasmussen and Williams 2006, eq. 4.17):
//
//   k(a, b) = s2 (1 + sqrt(5) r + 5/3 r^2) exp(-sqrt(5) r),  r^2 = sum_i (a_i - b_i)^2 / l_i^2.
//
// Twice differentiable, so rougher than the squared exponential and closer to what engineering
// responses look like (the usual choice for Bayesian optimisation since Snoek et al. 2012).
// Hyperparameters travel as one vector theta = [log l_1 .. log l_d, log s2, log noise variance],
// the layout the likelihood optimiser sees. Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_KERNEL_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_KERNEL_H_

#include "Eigen/Core"

namespace sprung::coordinator {

// Number of hyperparameters for d inputs: d length scales, signal variance, noise variance.
inline int NumHyperparameters(int d) { return d + 2; }

// The covariance parameters decoded from theta (exponentiated once, not per kernel call).
struct MaternParameters {
  Eigen::VectorXd inverse_squared_lengths;  // 1 / l_i^2
  double signal_variance = 1.0;
  double noise_variance = 0.0;

  // REQUIRES: theta.size() == NumHyperparameters(d) for some d >= 1.
  static MaternParameters FromTheta(const Eigen::VectorXd& theta);
};

// k(a, b) for two points given as rows or columns of length d.
double Matern52(const MaternParameters& p, const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& b);

// The n x n covariance of the rows of x, noise excluded. Symmetric positive semi-definite.
Eigen::MatrixXd KernelMatrix(const MaternParameters& p, const Eigen::MatrixXd& x);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_KERNEL_H_
