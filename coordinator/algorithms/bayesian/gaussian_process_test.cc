#include "coordinator/algorithms/bayesian/gaussian_process.h"

#include <cmath>

#include "Eigen/Eigenvalues"
#include "common/random.h"
#include "coordinator/algorithms/bayesian/hyperparameter_fit.h"
#include "coordinator/algorithms/bayesian/kernel.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

Eigen::MatrixXd RandomInputs(int n, int d, uint64_t seed) {
  Random rng(seed);
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = rng.UniformReal();
  }
  return x;
}

Eigen::VectorXd SmoothFunction(const Eigen::MatrixXd& x) {
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    y[i] = 10.0 + 3.0 * std::sin(4.0 * x(i, 0)) + x.row(i).squaredNorm();
  }
  return y;
}

Eigen::VectorXd Theta(int d, double length, double signal, double noise) {
  Eigen::VectorXd t(NumHyperparameters(d));
  t.head(d).setConstant(std::log(length));
  t[d] = std::log(signal);
  t[d + 1] = std::log(noise);
  return t;
}

TEST(GaussianProcess, PosteriorMeanInterpolatesNoiseFreeTrainingDataWithZeroVariance) {
  const Eigen::MatrixXd x = RandomInputs(15, 3, 1);
  const Eigen::VectorXd y = SmoothFunction(x);
  const GaussianProcess gp(x, y, Theta(3, 0.5, 1.0, 1e-12));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const GpPrediction p = gp.Predict(x.row(i).transpose());
    EXPECT_NEAR(p.mean, y[i], 1e-6 * std::abs(y[i])) << i;
    EXPECT_LT(p.variance, 1e-8) << i;
  }
  // Away from the data the model is uncertain again.
  EXPECT_GT(gp.Predict(Eigen::VectorXd::Constant(3, 2.0)).variance, 0.1);
}

double FiniteDifference(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                        const Eigen::VectorXd& theta, int j, double h) {
  Eigen::VectorXd plus = theta;
  Eigen::VectorXd minus = theta;
  plus[j] += h;
  minus[j] -= h;
  return (LogMarginalLikelihood(x, y, plus, nullptr) -
          LogMarginalLikelihood(x, y, minus, nullptr)) /
         (2.0 * h);
}

void ExpectGradientMatchesCentralDifference(int n, int d, const Eigen::VectorXd& theta) {
  const Eigen::MatrixXd x = RandomInputs(n, d, 7);
  double mean = 0.0;
  double scale = 1.0;
  const Eigen::VectorXd y = GaussianProcess::Standardise(SmoothFunction(x), &mean, &scale);
  Eigen::VectorXd gradient;
  LogMarginalLikelihood(x, y, theta, &gradient);
  ASSERT_EQ(gradient.size(), theta.size());
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    const double fd = FiniteDifference(x, y, theta, static_cast<int>(j), 1e-5);
    EXPECT_NEAR(gradient[j], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "theta[" << j << "]";
  }
}

TEST(GaussianProcess, LikelihoodGradientMatchesCentralFiniteDifferenceIn1D) {
  ExpectGradientMatchesCentralDifference(8, 1, Theta(1, 0.3, 1.5, 1e-3));
}

TEST(GaussianProcess, LikelihoodGradientMatchesCentralFiniteDifferenceWithFourLengthScales) {
  Eigen::VectorXd theta = Theta(4, 0.4, 0.8, 1e-2);
  theta[1] = std::log(1.3);
  theta[3] = std::log(0.15);
  ExpectGradientMatchesCentralDifference(20, 4, theta);
}

TEST(GaussianProcess, KernelMatrixIsPositiveDefinite) {
  const Eigen::MatrixXd x = RandomInputs(40, 4, 3);
  const MaternParameters p = MaternParameters::FromTheta(Theta(4, 0.3, 2.0, 1e-6));
  const Eigen::MatrixXd k = KernelMatrix(p, x);
  EXPECT_TRUE(k.isApprox(k.transpose(), 0.0));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(k);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  const Factorisation f = FactoriseCovariance(k, 0.0, 2.0);
  EXPECT_TRUE(f.ok);
  EXPECT_EQ(f.jitter, 0.0);
}

TEST(GaussianProcess, RepeatedPointsWithoutNoiseFactoriseByEscalatingJitter) {
  Eigen::MatrixXd x = RandomInputs(6, 2, 5);
  x.row(5) = x.row(4);
  const GaussianProcess gp(x, SmoothFunction(x), Theta(2, 0.5, 1.0, 1e-300));
  EXPECT_GT(gp.jitter(), 0.0);
  EXPECT_TRUE(std::isfinite(gp.Predict(x.row(0).transpose()).mean));
}

TEST(GaussianProcess, FittedHyperparametersRaiseTheLikelihoodAndStayInBounds) {
  const Eigen::MatrixXd x = RandomInputs(25, 2, 11);
  double mean = 0.0;
  double scale = 1.0;
  const Eigen::VectorXd y = GaussianProcess::Standardise(SmoothFunction(x), &mean, &scale);
  const HyperparameterBounds bounds = DefaultHyperparameterBounds(2);
  Random rng(2);
  const std::vector<Eigen::VectorXd> starts{DefaultTheta(2), RandomTheta(2, rng)};
  const Eigen::VectorXd fitted = FitHyperparameters(x, y, starts, bounds, 200);
  EXPECT_GT(LogMarginalLikelihood(x, y, fitted, nullptr),
            LogMarginalLikelihood(x, y, DefaultTheta(2), nullptr) + 1.0);
  EXPECT_TRUE((fitted.array() >= bounds.lower.array()).all());
  EXPECT_TRUE((fitted.array() <= bounds.upper.array()).all());
  // x1 carries the sine, x2 only a gentle square: the fit must find x1 the shorter scale.
  EXPECT_LT(fitted[0], fitted[1]);
}

TEST(GaussianProcess, AddPointKeepsThetaAndMakesThePointInterpolated) {
  const Eigen::MatrixXd x = RandomInputs(10, 2, 13);
  GaussianProcess gp(x, SmoothFunction(x), Theta(2, 0.4, 1.0, 1e-8));
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(2, 0.5);
  const GpPrediction before = gp.Predict(u);
  gp.AddPoint(u, before.mean);
  const GpPrediction after = gp.Predict(u);
  EXPECT_EQ(gp.size(), 11);
  EXPECT_NEAR(after.mean, before.mean, 1e-6 * std::abs(before.mean));
  EXPECT_LT(after.variance, 1e-3 * before.variance);
}

}  // namespace
}  // namespace sprung::coordinator
