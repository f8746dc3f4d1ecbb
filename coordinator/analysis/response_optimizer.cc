#include "coordinator/analysis/response_optimizer.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"

namespace sprung::analysis {
namespace {

// A goal with its bounds resolved.
struct Resolved {
  DesirabilityGoal goal;
  double lower, target, upper, shape, importance;
  const DoeFit* fit;
};

double Desirability(const Resolved& g, double y) {
  switch (g.goal) {
    case DesirabilityGoal::kMinimize:
      if (y <= g.target) return 1.0;
      if (y >= g.upper) return 0.0;
      return std::pow((g.upper - y) / (g.upper - g.target), g.shape);
    case DesirabilityGoal::kMaximize:
      if (y >= g.target) return 1.0;
      if (y <= g.lower) return 0.0;
      return std::pow((y - g.lower) / (g.target - g.lower), g.shape);
    case DesirabilityGoal::kTarget:
      if (y < g.lower || y > g.upper) return 0.0;
      if (y <= g.target) {
        return g.target == g.lower ? 1.0 : std::pow((y - g.lower) / (g.target - g.lower), g.shape);
      }
      return g.target == g.upper ? 1.0 : std::pow((g.upper - y) / (g.upper - g.target), g.shape);
  }
  return 0.0;
}

absl::StatusOr<Resolved> Resolve(const ResponseGoal& goal, std::size_t index, const DoeFit& first) {
  const std::string field = absl::StrCat("goals[", index, "] (", goal.name, ")");
  if (goal.fit == nullptr) return FieldError(field, "no fit");
  const DoeFit& fit = *goal.fit;
  if (fit.coding.size() != first.coding.size()) {
    return FieldError(field, "fitted on other factors");
  }
  for (std::size_t f = 0; f < fit.coding.size(); ++f) {
    if (fit.coding[f].name != first.coding[f].name) {
      return FieldError(field, "fitted on other factors");
    }
  }
  if (!(goal.shape > 0) || !(goal.importance > 0)) {
    return FieldError(field, "shape and importance must be > 0");
  }
  const auto [lo, hi] = std::minmax_element(fit.fits.begin(), fit.fits.end());
  Resolved r{goal.goal,  goal.lower.value_or(*lo), 0,   goal.upper.value_or(*hi),
             goal.shape, goal.importance,          &fit};
  switch (goal.goal) {
    case DesirabilityGoal::kMinimize:
      r.target = goal.target.value_or(r.lower);
      if (!(r.target < r.upper)) {
        return FieldError(field, "needs target < upper");
      }
      break;
    case DesirabilityGoal::kMaximize:
      r.target = goal.target.value_or(r.upper);
      if (!(r.lower < r.target)) {
        return FieldError(field, "needs lower < target");
      }
      break;
    case DesirabilityGoal::kTarget:
      if (!goal.target) return FieldError(field, "no target");
      r.target = *goal.target;
      if (!(r.lower <= r.target && r.target <= r.upper && r.lower < r.upper)) {
        return FieldError(field, "needs lower <= target <= upper, lower < upper");
      }
      break;
  }
  return r;
}

}  // namespace

absl::StatusOr<ResponseOptimum> OptimizeResponses(const std::vector<ResponseGoal>& goals) {
  if (goals.empty()) return absl::InvalidArgumentError("goals: none given");
  if (goals[0].fit == nullptr) return absl::InvalidArgumentError("goals[0]: no fit");
  const DoeFit& first = *goals[0].fit;
  std::vector<Resolved> resolved;
  double total_importance = 0;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(Resolved r, Resolve(goals[i], i, first));
    total_importance += r.importance;
    resolved.push_back(r);
  }
  const int k = static_cast<int>(first.coding.size());

  auto composite = [&](const std::vector<double>& x) {
    // Weighted geometric mean, through logs; any d = 0 makes D = 0.
    double log_sum = 0;
    for (const Resolved& g : resolved) {
      const double d = Desirability(g, g.fit->Predict(x));
      if (d <= 0) return 0.0;
      log_sum += g.importance * std::log(d);
    }
    return std::exp(log_sum / total_importance);
  };

  // Grid: the largest level count with levels^k <= 1e5, at least 3 (ends and centre).
  int levels = 3;
  while (std::pow(levels + 1.0, k) <= 1e5 && levels < 101) ++levels;
  std::vector<double> best(k, 0.0), x(k);
  double best_d = -1;
  std::vector<int> digit(k, 0);
  while (true) {
    for (int f = 0; f < k; ++f) x[f] = -1.0 + 2.0 * digit[f] / (levels - 1);
    const double d = composite(x);
    if (d > best_d) {
      best_d = d;
      best = x;
    }
    int f = 0;
    while (f < k && ++digit[f] == levels) digit[f++] = 0;
    if (f == k) break;
  }
  // Compass search: try +-step along each axis, keep any improvement, halve when stuck.
  // Every accepted move raises D strictly; the cap only bounds a pathological crawl.
  int moves = 0;
  for (double step = 1.0 / (levels - 1); step > 1e-9 && moves < 100000; ++moves) {
    bool improved = false;
    for (int f = 0; f < k; ++f) {
      for (double sign : {-1.0, 1.0}) {
        x = best;
        x[f] = std::clamp(x[f] + sign * step, -1.0, 1.0);
        const double d = composite(x);
        if (d > best_d) {
          best_d = d;
          best = x;
          improved = true;
        }
      }
    }
    if (!improved) step /= 2;
  }

  ResponseOptimum optimum;
  optimum.coded = best;
  for (int f = 0; f < k; ++f) optimum.natural.push_back(first.coding[f].Decode(best[f]));
  for (const Resolved& g : resolved) {
    const double y = g.fit->Predict(best);
    optimum.predicted.push_back(y);
    optimum.desirability.push_back(Desirability(g, y));
  }
  optimum.composite = best_d;
  return optimum;
}

}  // namespace sprung::analysis
