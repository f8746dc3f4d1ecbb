#include "coordinator/algorithms/bayesian/hyperparameter_fit.h"

#include <cmath>
#include <exception>
#include <limits>

#include "coordinator/algorithms/bayesian/gaussian_process.h"
#include "coordinator/algorithms/bayesian/kernel.h"
#include "nlopt.hpp"

namespace sprung::coordinator {
namespace {

struct Objective {
  const Eigen::MatrixXd* x;
  const Eigen::VectorXd* y;
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_theta;
};

// NLopt minimises; the objective is -lml. The best point seen is recorded here because NLopt
// may stop by exception (roundoff_limited) after finding it.
double NegativeLml(const std::vector<double>& t, std::vector<double>& grad, void* data) {
  Objective& o = *static_cast<Objective*>(data);
  const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
  Eigen::VectorXd g;
  const double lml = LogMarginalLikelihood(*o.x, *o.y, theta, grad.empty() ? nullptr : &g);
  if (!std::isfinite(lml)) {
    // Steer away without poisoning L-BFGS's curvature estimate with infinities.
    if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
    return 1e300;
  }
  if (lml > o.best) {
    o.best = lml;
    o.best_theta = theta;
  }
  for (size_t i = 0; i < grad.size(); ++i) grad[i] = -g[i];
  return -lml;
}

}  // namespace

HyperparameterBounds DefaultHyperparameterBounds(int d) {
  HyperparameterBounds b;
  b.lower.resize(NumHyperparameters(d));
  b.upper.resize(NumHyperparameters(d));
  b.lower.head(d).setConstant(std::log(0.01));
  b.upper.head(d).setConstant(std::log(20.0));
  b.lower[d] = std::log(0.05);
  b.upper[d] = std::log(20.0);
  b.lower[d + 1] = std::log(1e-6);
  b.upper[d + 1] = std::log(1.0);
  return b;
}

Eigen::VectorXd DefaultTheta(int d) {
  Eigen::VectorXd t(NumHyperparameters(d));
  t.head(d).setConstant(std::log(0.5));
  t[d] = 0.0;
  t[d + 1] = std::log(1e-4);
  return t;
}

Eigen::VectorXd RandomTheta(int d, Random& rng) {
  Eigen::VectorXd t(NumHyperparameters(d));
  for (int i = 0; i < d; ++i) t[i] = rng.UniformReal(std::log(0.05), std::log(2.0));
  t[d] = rng.UniformReal(std::log(0.3), std::log(3.0));
  t[d + 1] = rng.UniformReal(std::log(1e-6), std::log(1e-2));
  return t;
}

Eigen::VectorXd FitHyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   const std::vector<Eigen::VectorXd>& starts,
                                   const HyperparameterBounds& bounds, int max_evaluations) {
  const unsigned m = static_cast<unsigned>(bounds.lower.size());
  const std::vector<double> lower(bounds.lower.data(), bounds.lower.data() + m);
  const std::vector<double> upper(bounds.upper.data(), bounds.upper.data() + m);
  Eigen::VectorXd best_theta = starts.front().cwiseMax(bounds.lower).cwiseMin(bounds.upper);
  double best = -std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& start : starts) {
    Objective objective{&x, &y, -std::numeric_limits<double>::infinity(), Eigen::VectorXd()};
    const Eigen::VectorXd clamped = start.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
    std::vector<double> t(clamped.data(), clamped.data() + m);
    try {
      nlopt::opt opt(nlopt::LD_LBFGS, m);
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);
      opt.set_min_objective(NegativeLml, &objective);
      opt.set_maxeval(max_evaluations);
      opt.set_ftol_rel(1e-9);
      opt.set_xtol_rel(1e-7);
      double value = 0.0;
      opt.optimize(t, value);
    } catch (const std::exception&) {
      // roundoff_limited and friends: keep the best point the objective recorded.
    }
    if (objective.best > best) {
      best = objective.best;
      best_theta = objective.best_theta;
    }
  }
  return best_theta;
}

}  // namespace sprung::coordinator
