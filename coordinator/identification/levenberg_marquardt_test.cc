#include "coordinator/identification/levenberg_marquardt.h"

#include "Eigen/Dense"
#include "common/random.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// Rosenbrock's valley as least squares: r = (10 (y - x^2), 1 - x); the exact optimum is (1, 1)
// with cost 0, from the classic start (-1.2, 1).
TEST(LevenbergMarquardtTest, ReachesTheExactOptimumOfRosenbrocksValley) {
  BatchResiduals residuals = [](const std::vector<Eigen::VectorXd>& points)
      -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
    std::vector<std::optional<Eigen::VectorXd>> out;
    for (const Eigen::VectorXd& p : points) {
      Eigen::VectorXd r(2);
      r << 10.0 * (p[1] - p[0] * p[0]), 1.0 - p[0];
      out.emplace_back(r);
    }
    return out;
  };
  LmOptions options;
  options.max_iterations = 200;
  options.cost_tolerance = 1e-15;
  absl::StatusOr<LmResult> r = LevenbergMarquardt(
      residuals, Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5),
      {"x", "y"}, options);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_NEAR(r->x[0], 1.0, 1e-5);
  EXPECT_NEAR(r->x[1], 1.0, 1e-5);
  EXPECT_LT(r->cost, 1e-10);
}

// A straight line through noisy points: LM must land on the ordinary least-squares solution
// (X^T X)^-1 X^T y, and its standard errors must equal the closed form
// sqrt(diag(s^2 (X^T X)^-1)), s^2 = RSS / (m - 2).
TEST(LevenbergMarquardtTest, LinearFitMatchesTheClosedFormEstimatesAndStandardErrors) {
  const int m = 200;
  Random random(7);
  Eigen::MatrixXd x(m, 2);
  Eigen::VectorXd y(m);
  for (int i = 0; i < m; ++i) {
    const double t = i / 20.0;
    x(i, 0) = 1.0;
    x(i, 1) = t;
    y[i] = 2.5 - 0.7 * t + 0.3 * random.Normal();
  }
  BatchResiduals residuals = [&](const std::vector<Eigen::VectorXd>& points)
      -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
    std::vector<std::optional<Eigen::VectorXd>> out;
    for (const Eigen::VectorXd& p : points) out.emplace_back(Eigen::VectorXd(x * p - y));
    return out;
  };
  absl::StatusOr<LmResult> r = LevenbergMarquardt(residuals, Eigen::Vector2d(0, 0),
                                                  Eigen::Vector2d(-10, -10),
                                                  Eigen::Vector2d(10, 10), {"a", "b"}, {});
  ASSERT_TRUE(r.ok()) << r.status();
  const Eigen::Vector2d beta = (x.transpose() * x).ldlt().solve(x.transpose() * y);
  const double s2 = (x * beta - y).squaredNorm() / (m - 2);
  const Eigen::Matrix2d cov = s2 * (x.transpose() * x).inverse();
  EXPECT_NEAR(r->x[0], beta[0], 1e-7);
  EXPECT_NEAR(r->x[1], beta[1], 1e-7);
  EXPECT_NEAR(r->std_error[0], std::sqrt(cov(0, 0)), 1e-4 * std::sqrt(cov(0, 0)));
  EXPECT_NEAR(r->std_error[1], std::sqrt(cov(1, 1)), 1e-4 * std::sqrt(cov(1, 1)));
  EXPECT_NEAR(r->correlation(0, 1), cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1)), 1e-4);
  EXPECT_TRUE(r->warnings.empty());
}

// Two parameters that only act as their sum cannot be told apart: the fit must say so.
TEST(LevenbergMarquardtTest, WarnsWhenParametersOnlyActTogether) {
  BatchResiduals residuals = [](const std::vector<Eigen::VectorXd>& points)
      -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
    std::vector<std::optional<Eigen::VectorXd>> out;
    for (const Eigen::VectorXd& p : points) {
      Eigen::VectorXd r(3);
      r << p[0] + p[1] - 1.0, 2.0 * (p[0] + p[1]) - 2.1, p[2] - 3.0;
      out.emplace_back(r);
    }
    return out;
  };
  absl::StatusOr<LmResult> r =
      LevenbergMarquardt(residuals, Eigen::Vector3d(0.2, 0.2, 0), Eigen::Vector3d(-5, -5, -5),
                         Eigen::Vector3d(5, 5, 3), {"a", "b", "c"}, {});
  ASSERT_TRUE(r.ok()) << r.status();
  bool singular = false, at_bound = false;
  for (const std::string& w : r->warnings) {
    singular |= w.find("near-singular") != std::string::npos;
    at_bound |= w.find("c = 3 is at a bound") != std::string::npos;
  }
  EXPECT_TRUE(singular);
  EXPECT_TRUE(at_bound);
}

}  // namespace
}  // namespace sprung::coordinator::identification
