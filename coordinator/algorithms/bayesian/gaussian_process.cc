#include "coordinator/algorithms/bayesian/gaussian_process.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sprung::coordinator {
namespace {

constexpr double kSqrt5 = 2.2360679774997896964;

}  // namespace

Factorisation FactoriseCovariance(const Eigen::MatrixXd& kernel, double noise_variance,
                                  double signal_variance) {
  Factorisation f;
  Eigen::MatrixXd k = kernel;
  k.diagonal().array() += noise_variance;
  f.llt.compute(k);
  if (f.llt.info() == Eigen::Success) {
    f.ok = true;
    return f;
  }
  for (double jitter = 1e-10 * signal_variance; jitter <= 1e-2 * signal_variance * 1.0001;
       jitter *= 10.0) {
    Eigen::MatrixXd kj = k;
    kj.diagonal().array() += jitter;
    f.llt.compute(kj);
    if (f.llt.info() == Eigen::Success) {
      f.jitter = jitter;
      f.ok = true;
      return f;
    }
  }
  return f;
}

double LogMarginalLikelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) {
  const Eigen::Index n = x.rows();
  const int d = static_cast<int>(x.cols());
  const MaternParameters p = MaternParameters::FromTheta(theta);
  const Eigen::MatrixXd kf = KernelMatrix(p, x);
  const Factorisation f = FactoriseCovariance(kf, p.noise_variance, p.signal_variance);
  if (!f.ok) return -std::numeric_limits<double>::infinity();
  const Eigen::VectorXd alpha = f.llt.solve(y);
  const Eigen::MatrixXd& l = f.llt.matrixLLT();
  double log_det_half = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) log_det_half += std::log(l(i, i));
  const double lml = -0.5 * y.dot(alpha) - log_det_half -
                     0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
  if (gradient == nullptr) return lml;

  // d lml / d theta_j = 1/2 tr((alpha alpha^T - K^-1) dK/dtheta_j) = 1/2 sum(W o dK/dtheta_j).
  Eigen::MatrixXd w = -f.llt.solve(Eigen::MatrixXd::Identity(n, n));
  w.noalias() += alpha * alpha.transpose();
  gradient->setZero(NumHyperparameters(d));
  // For Matern 5/2, dk/d log l_i = s2 5/3 (1 + sqrt5 r) exp(-sqrt5 r) (a_i - b_i)^2 / l_i^2,
  // which vanishes on the diagonal; off-diagonal pairs are counted twice by symmetry.
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < a; ++b) {
      const Eigen::ArrayXd d2 =
          (x.row(a) - x.row(b)).transpose().array().square() * p.inverse_squared_lengths.array();
      const double r = std::sqrt(d2.sum());
      const double common =
          p.signal_variance * (5.0 / 3.0) * (1.0 + kSqrt5 * r) * std::exp(-kSqrt5 * r) * w(a, b);
      gradient->head(d) += (common * d2).matrix();
    }
  }
  // The factor 2 of the symmetric pairs cancels the 1/2 of the trace formula.
  (*gradient)[d] = 0.5 * (w.array() * kf.array()).sum();    // dK/d log s2 = Kf
  (*gradient)[d + 1] = 0.5 * p.noise_variance * w.trace();  // dK/d log noise = noise I
  return lml;
}

Eigen::VectorXd GaussianProcess::Standardise(const Eigen::VectorXd& y, double* mean,
                                             double* scale) {
  const double m = y.mean();
  const double var =
      y.size() > 1 ? (y.array() - m).square().sum() / static_cast<double>(y.size() - 1) : 0.0;
  const double s = var > 0.0 ? std::sqrt(var) : 1.0;
  *mean = m;
  *scale = s;
  return ((y.array() - m) / s).matrix();
}

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                 const Eigen::VectorXd& theta)
    : x_(x), theta_(theta), params_(MaternParameters::FromTheta(theta)) {
  y_ = Standardise(y, &y_mean_, &y_scale_);
  Factorise();
}

void GaussianProcess::Factorise() {
  factor_ = FactoriseCovariance(KernelMatrix(params_, x_), params_.noise_variance,
                                params_.signal_variance);
  alpha_ = factor_.ok ? Eigen::VectorXd(factor_.llt.solve(y_)) : Eigen::VectorXd::Zero(y_.size());
}

GpPrediction GaussianProcess::Predict(const Eigen::VectorXd& u) const {
  const Eigen::Index n = x_.rows();
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i) k[i] = Matern52(params_, x_.row(i).transpose(), u);
  GpPrediction p;
  if (!factor_.ok) {  // prior: only reachable with non-finite data
    p.mean = y_mean_;
    p.variance = params_.signal_variance * y_scale_ * y_scale_;
    return p;
  }
  p.mean = y_mean_ + y_scale_ * k.dot(alpha_);
  const Eigen::VectorXd v = factor_.llt.matrixL().solve(k);
  p.variance = std::max(0.0, params_.signal_variance - v.squaredNorm()) * y_scale_ * y_scale_;
  return p;
}

void GaussianProcess::AddPoint(const Eigen::VectorXd& u, double y) {
  const Eigen::Index n = x_.rows();
  x_.conservativeResize(n + 1, Eigen::NoChange);
  x_.row(n) = u.transpose();
  y_.conservativeResize(n + 1);
  y_[n] = (y - y_mean_) / y_scale_;
  Factorise();
}

}  // namespace sprung::coordinator
