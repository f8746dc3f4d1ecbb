#include "coordinator/algorithms/bayesian/kernel.h"

#include <cmath>

namespace sprung::coordinator {
namespace {

constexpr double kSqrt5 = 2.2360679774997896964;

double Matern52OfR2(double signal_variance, double r2) {
  const double r = std::sqrt(r2);
  return signal_variance * (1.0 + kSqrt5 * r + (5.0 / 3.0) * r2) * std::exp(-kSqrt5 * r);
}

}  // namespace

MaternParameters MaternParameters::FromTheta(const Eigen::VectorXd& theta) {
  const int d = static_cast<int>(theta.size()) - 2;
  MaternParameters p;
  p.inverse_squared_lengths = (-2.0 * theta.head(d).array()).exp().matrix();
  p.signal_variance = std::exp(theta[d]);
  p.noise_variance = std::exp(theta[d + 1]);
  return p;
}

double Matern52(const MaternParameters& p, const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double r2 = ((a - b).array().square() * p.inverse_squared_lengths.array()).sum();
  return Matern52OfR2(p.signal_variance, r2);
}

Eigen::MatrixXd KernelMatrix(const MaternParameters& p, const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    k(i, i) = p.signal_variance;
    for (Eigen::Index j = 0; j < i; ++j) {
      const double r2 =
          ((x.row(i) - x.row(j)).array().square() * p.inverse_squared_lengths.transpose().array())
              .sum();
      k(i, j) = k(j, i) = Matern52OfR2(p.signal_variance, r2);
    }
  }
  return k;
}

}  // namespace sprung::coordinator
