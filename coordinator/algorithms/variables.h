// Design-variable handling shared by the algorithms: checking a Problem, and repairing a
// candidate so it lies inside its bounds, on whole numbers for integer variables and on the
// listed levels for discrete ones. Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_VARIABLES_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_VARIABLES_H_

#include <vector>

#include "absl/status/status.h"
#include "coordinator/algorithms/algorithm.h"
#include "common/random.h"

namespace sprung::coordinator {

// OK when the problem has at least one variable, finite bounds with lower <= upper, integer
// variables with at least one whole number in range, levels that are finite, strictly
// increasing and inside [lower, upper], num_objectives >= 1 and num_constraints >= 0.
// INVALID_ARGUMENT naming the variable (by index and name) otherwise.
absl::Status ValidateProblem(const Problem& problem);

// The value of one variable moved into its domain: clamped to [lower, upper]; then rounded
// to the nearest whole number (halves away from zero, kept in range) if integer; then
// snapped to the nearest level (ties to the lower level) if it has levels.
// REQUIRES: ValidateProblem accepted the variable; `value` is not NaN.
double RepairValue(const Variable& variable, double value);

// RepairValue for every coordinate. REQUIRES: x.size() == variables.size().
void Repair(const std::vector<Variable>& variables, std::vector<double>& x);

// The range the variation operators work in: [lower, upper] for continuous and integer
// variables, [first level, last level] for discrete ones.
double EffectiveLower(const Variable& variable);
double EffectiveUpper(const Variable& variable);

// A uniformly random point of the domain: continuous variables uniform in [lower, upper),
// integer ones uniform over their whole numbers, discrete ones uniform over their levels
// (so a coarse level set is sampled evenly, not in proportion to the gaps between levels).
std::vector<double> RandomPoint(const std::vector<Variable>& variables, Random& rng);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_VARIABLES_H_
