// Response optimiser over fitted DOE models (Derringer and Suich, J. Quality Technology 12,
// 1980): each response gets a desirability d in [0, 1] from its goal, the composite is the
// importance-weighted geometric mean D = (prod d_i^{w_i})^{1 / sum w_i}, and D is maximised
// over the coded factor box [-1, 1]^k (the region the experiment covered: the model is not
// trusted outside it). Blocks are averaged out (see DoeFit::Predict).
//
// Search: a full grid (up to about 10^5 points; at least 3 levels per factor, so up to
// 10 factors) then a compass search from the best grid point, halving the step to 1e-9.
// Deterministic; the first of equal optima in grid order wins. Pure; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_RESPONSE_OPTIMIZER_H_
#define SPRUNG_COORDINATOR_ANALYSIS_RESPONSE_OPTIMIZER_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/analysis/doe_analysis.h"

namespace sprung::analysis {

enum class DesirabilityGoal { kMinimize, kMaximize, kTarget };

struct ResponseGoal {
  std::string name;             // the response, for messages and reports
  const DoeFit* fit = nullptr;  // borrowed; must outlive the call
  DesirabilityGoal goal = DesirabilityGoal::kMinimize;
  // Minimize: d = 1 at or below target, 0 at or above upper. Maximize: 0 at or below lower,
  // 1 at or above target. Target: 0 outside [lower, upper], 1 at target. Unset bounds are
  // the smallest and largest fitted value over the runs; an unset target is lower
  // (Minimize), upper (Maximize) or required (Target).
  std::optional<double> lower, target, upper;
  // Shape exponent: 1 linear, > 1 insists on getting close to the target, < 1 is lenient.
  double shape = 1.0;
  double importance = 1.0;  // > 0
};

struct ResponseOptimum {
  std::vector<double> coded;         // one per factor, in [-1, 1]
  std::vector<double> natural;       // decoded with the first fit's coding
  std::vector<double> predicted;     // per goal
  std::vector<double> desirability;  // per goal
  double composite = 0;              // D
};

// INVALID_ARGUMENT when there are no goals, a fit is null, the fits disagree on their
// factors, a Target goal has no target, bounds are out of order (lower < target < upper
// as applicable), or shape or importance is not positive. The message names the goal.
absl::StatusOr<ResponseOptimum> OptimizeResponses(const std::vector<ResponseGoal>& goals);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_RESPONSE_OPTIMIZER_H_
