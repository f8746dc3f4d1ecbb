// A Gaussian-process regression model (Rasmussen and Williams 2006, ch. 2 and 5) of one output
// over inputs already mapped to the unit box. Targets are standardised internally (mean 0, sd
// 1; the sd taken as 1 when every target is equal), so the hyperparameter bounds of
// hyperparameter_fit.h mean the same thing for every output; predictions are returned in the
// targets' own units. The covariance is Matern 5/2 ARD (kernel.h) plus noise variance on the
// diagonal. Thread-compatible; a GaussianProcess owns copies of its data.
//
//   GaussianProcess gp(x, y, theta);     // theta from FitHyperparameters
//   GpPrediction p = gp.Predict(u);      // p.mean, p.variance at a unit-box point u
//   gp.AddPoint(u, p.mean);              // Kriging believer: same theta, same standardisation
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_GAUSSIAN_PROCESS_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_GAUSSIAN_PROCESS_H_

#include "Eigen/Cholesky"
#include "Eigen/Core"
#include "coordinator/algorithms/bayesian/kernel.h"

namespace sprung::coordinator {

struct GpPrediction {
  double mean = 0.0;
  double variance = 0.0;  // of the latent function (noise excluded), >= 0
};

// Cholesky factor of K + noise I, escalating a diagonal jitter when the factorisation fails:
// 1e-10 s2 first, then ten times more up to 1e-2 s2. `jitter` is what was added (0 if none).
// ok is false only when even the largest jitter fails (non-finite entries).
struct Factorisation {
  Eigen::LLT<Eigen::MatrixXd> llt;
  double jitter = 0.0;
  bool ok = false;
};
Factorisation FactoriseCovariance(const Eigen::MatrixXd& kernel, double noise_variance,
                                  double signal_variance);

// The log marginal likelihood log p(y | x, theta) of standardised targets y (R&W eq. 2.30) and,
// when `gradient` is non-null, its gradient with respect to theta (R&W eq. 5.9, analytic).
// -infinity when the covariance cannot be factorised.
// REQUIRES: x.rows() == y.size() >= 1, theta.size() == NumHyperparameters(x.cols()).
double LogMarginalLikelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& theta, Eigen::VectorXd* gradient);

class GaussianProcess {
 public:
  // Rows of x are the training inputs (unit box), y the raw targets.
  // REQUIRES: x.rows() == y.size() >= 1, theta.size() == NumHyperparameters(x.cols()),
  // finite values.
  GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& theta);

  // Posterior at u (length d), in the targets' units.
  GpPrediction Predict(const Eigen::VectorXd& u) const;

  // Appends (u, y) and refactorises, keeping theta and the standardisation of the original
  // targets (Ginsbourger et al. 2010's Kriging believer adds y = the posterior mean).
  void AddPoint(const Eigen::VectorXd& u, double y);

  // Standardised targets, as LogMarginalLikelihood takes them.
  static Eigen::VectorXd Standardise(const Eigen::VectorXd& y, double* mean, double* scale);

  int size() const { return static_cast<int>(x_.rows()); }
  double jitter() const { return factor_.jitter; }
  const Eigen::VectorXd& theta() const { return theta_; }

 private:
  void Factorise();

  Eigen::MatrixXd x_;
  Eigen::VectorXd y_;  // standardised
  double y_mean_ = 0.0;
  double y_scale_ = 1.0;
  Eigen::VectorXd theta_;
  MaternParameters params_;
  Factorisation factor_;
  Eigen::VectorXd alpha_;  // (K + noise I)^-1 y
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_GAUSSIAN_PROCESS_H_
