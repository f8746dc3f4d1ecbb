#include "coordinator/algorithms/bayesian/unit_box.h"

#include <algorithm>

#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {

Eigen::VectorXd ToUnit(const std::vector<Variable>& variables, const std::vector<double>& x) {
  Eigen::VectorXd u(static_cast<Eigen::Index>(variables.size()));
  for (size_t i = 0; i < variables.size(); ++i) {
    const double lo = EffectiveLower(variables[i]);
    const double hi = EffectiveUpper(variables[i]);
    u[static_cast<Eigen::Index>(i)] = hi > lo ? (x[i] - lo) / (hi - lo) : 0.0;
  }
  return u;
}

std::vector<double> FromUnit(const std::vector<Variable>& variables, const Eigen::VectorXd& u) {
  std::vector<double> x(variables.size());
  for (size_t i = 0; i < variables.size(); ++i) {
    const double lo = EffectiveLower(variables[i]);
    const double hi = EffectiveUpper(variables[i]);
    const double t = std::clamp(u[static_cast<Eigen::Index>(i)], 0.0, 1.0);
    x[i] = RepairValue(variables[i], lo + t * (hi - lo));
  }
  return x;
}

Eigen::VectorXd SnapUnit(const std::vector<Variable>& variables, const Eigen::VectorXd& u) {
  return ToUnit(variables, FromUnit(variables, u));
}

bool HasDiscreteVariables(const std::vector<Variable>& variables) {
  return std::any_of(variables.begin(), variables.end(),
                     [](const Variable& v) { return v.integer || !v.levels.empty(); });
}

}  // namespace sprung::coordinator
