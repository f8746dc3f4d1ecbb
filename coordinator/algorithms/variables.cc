#include "coordinator/algorithms/variables.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace sprung::coordinator {
namespace {

std::string Name(const Problem& problem, size_t i) {
  return absl::StrCat("variables[", i, "] (\"", problem.variables[i].name, "\")");
}

}  // namespace

absl::Status ValidateProblem(const Problem& problem) {
  if (problem.variables.empty()) {
    return absl::InvalidArgumentError("problem.variables is empty");
  }
  if (problem.num_objectives < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("problem.num_objectives must be >= 1, got ", problem.num_objectives));
  }
  if (problem.num_constraints < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("problem.num_constraints must be >= 0, got ", problem.num_constraints));
  }
  for (size_t i = 0; i < problem.variables.size(); ++i) {
    const Variable& v = problem.variables[i];
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper)) {
      return absl::InvalidArgumentError(absl::StrCat(Name(problem, i), " has non-finite bounds"));
    }
    if (v.lower > v.upper) {
      return absl::InvalidArgumentError(
          absl::StrCat(Name(problem, i), ": lower ", v.lower, " > upper ", v.upper));
    }
    if (v.integer && std::ceil(v.lower) > std::floor(v.upper)) {
      return absl::InvalidArgumentError(absl::StrCat(Name(problem, i), " is integer but [", v.lower,
                                                     ", ", v.upper, "] holds no whole number"));
    }
    for (size_t k = 0; k < v.levels.size(); ++k) {
      const double level = v.levels[k];
      if (!std::isfinite(level) || level < v.lower || level > v.upper) {
        return absl::InvalidArgumentError(absl::StrCat(Name(problem, i), ".levels[", k,
                                                       "] = ", level, " is outside [", v.lower,
                                                       ", ", v.upper, "]"));
      }
      if (k > 0 && !(level > v.levels[k - 1])) {
        return absl::InvalidArgumentError(
            absl::StrCat(Name(problem, i), ".levels must be strictly increasing (index ", k, ")"));
      }
    }
  }
  return absl::OkStatus();
}

double RepairValue(const Variable& variable, double value) {
  value = std::clamp(value, variable.lower, variable.upper);
  if (variable.integer) {
    value = std::round(value);
    // Rounding can leave the range when a bound is fractional (e.g. [0.5, 3.2]).
    if (value < variable.lower) value += 1.0;
    if (value > variable.upper) value -= 1.0;
  }
  if (!variable.levels.empty()) {
    const std::vector<double>& levels = variable.levels;
    auto it = std::lower_bound(levels.begin(), levels.end(), value);
    if (it == levels.end()) return levels.back();
    if (it == levels.begin()) return levels.front();
    const double above = *it;
    const double below = *(it - 1);
    return (value - below <= above - value) ? below : above;
  }
  return value;
}

void Repair(const std::vector<Variable>& variables, std::vector<double>& x) {
  for (size_t i = 0; i < variables.size(); ++i) x[i] = RepairValue(variables[i], x[i]);
}

double EffectiveLower(const Variable& variable) {
  return variable.levels.empty() ? variable.lower : variable.levels.front();
}

double EffectiveUpper(const Variable& variable) {
  return variable.levels.empty() ? variable.upper : variable.levels.back();
}

std::vector<double> RandomPoint(const std::vector<Variable>& variables, Random& rng) {
  std::vector<double> x(variables.size());
  for (size_t i = 0; i < variables.size(); ++i) {
    const Variable& v = variables[i];
    if (!v.levels.empty()) {
      x[i] = v.levels[rng.UniformInt(v.levels.size())];
    } else if (v.integer) {
      const double first = std::ceil(v.lower);
      const uint64_t count = static_cast<uint64_t>(std::floor(v.upper) - first) + 1;
      x[i] = first + static_cast<double>(rng.UniformInt(count));
    } else {
      x[i] = rng.UniformReal(v.lower, v.upper);
    }
  }
  return x;
}

}  // namespace sprung::coordinator
