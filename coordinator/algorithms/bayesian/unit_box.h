// The map between a problem's variables and the unit box the Gaussian processes work in:
// u_i = (x_i - lower_i) / (upper_i - lower_i) over the effective bounds of variables.h (a
// variable with lower == upper maps to 0). Integer and level variables are snapped on the way
// back, so every point the optimiser proposes or models is one the problem can evaluate.
// Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_UNIT_BOX_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_UNIT_BOX_H_

#include <vector>

#include "Eigen/Core"
#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

// REQUIRES: x.size() == variables.size().
Eigen::VectorXd ToUnit(const std::vector<Variable>& variables, const std::vector<double>& x);

// The variable-space point for u (clamped into [0, 1]), repaired by variables.h's Repair:
// integer variables rounded, level variables moved to the nearest level.
// REQUIRES: u.size() == variables.size(), no NaN.
std::vector<double> FromUnit(const std::vector<Variable>& variables, const Eigen::VectorXd& u);

// FromUnit followed by ToUnit: u moved onto the nearest evaluable point.
Eigen::VectorXd SnapUnit(const std::vector<Variable>& variables, const Eigen::VectorXd& u);

// True when some variable is integer or has levels (snapping can move a point).
bool HasDiscreteVariables(const std::vector<Variable>& variables);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_UNIT_BOX_H_
