#include "coordinator/analysis/sweep.h"

#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/field_error.h"
#include "common/status_macros.h"

namespace sprung::analysis {
namespace {

absl::Status CheckAssignments(const std::vector<std::pair<std::string, double>>& values,
                              const std::string& field) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto& [name, value] = values[i];
    if (name.empty() || !names.insert(name).second || !std::isfinite(value)) {
      return absl::InvalidArgumentError(absl::StrCat(
          field, "[", i, "] (", name, "): names must be non-empty and distinct, values finite"));
    }
  }
  return absl::OkStatus();
}

// Points of a stepped axis: the step count with a 1e-9 relative tolerance, so 10,000 to
// 200,000 by 10,000 has 20 points even when (stop - start) / step rounds to 18.999999.
int StepCount(const SweepAxis& axis) {
  return static_cast<int>(std::floor((axis.stop - axis.start) / *axis.step + 1e-9)) + 1;
}

}  // namespace

absl::Status SweepPlanOptions::Validate() const {
  SPRUNG_RETURN_IF_ERROR(CheckAssignments(nominal, "nominal"));
  if (axes.empty()) return absl::InvalidArgumentError("axes: none given");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const SweepAxis& axis = axes[i];
    const std::string field = absl::StrCat("axes[", i, "]");
    if (axis.parameter.empty()) {
      return FieldError(absl::StrCat(field, ".parameter"), "empty");
    }
    SPRUNG_RETURN_IF_ERROR(CheckAssignments(axis.hold, absl::StrCat(field, ".hold")));
    for (const auto& [name, value] : axis.hold) {
      if (name == axis.parameter) {
        return FieldError(absl::StrCat(field, ".hold"),
                          absl::StrCat("holds the swept parameter ", name));
      }
    }
    if (!std::isfinite(axis.start) || !std::isfinite(axis.stop)) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, " (", axis.parameter, "): start and stop must be finite"));
    }
    if (axis.step.has_value() == axis.count.has_value()) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, " (", axis.parameter, "): give exactly one of step and count"));
    }
    if (axis.step) {
      const double step = *axis.step;
      if (!std::isfinite(step) || step == 0 ||
          (axis.stop != axis.start && (axis.stop - axis.start) / step < 0)) {
        return absl::InvalidArgumentError(absl::StrCat(
            field, ".step (", axis.parameter, "): must be non-zero and lead from start to stop"));
      }
      if (StepCount(axis) > 100000) {
        return absl::InvalidArgumentError(
            absl::StrCat(field, ".step (", axis.parameter, "): more than 100,000 points"));
      }
    } else {
      const int count = *axis.count;
      if (count < 1 || count > 100000 || (count == 1 && axis.start != axis.stop) ||
          (count > 1 && axis.start == axis.stop)) {
        return absl::InvalidArgumentError(absl::StrCat(
            field, ".count (", axis.parameter, "): 2 to 100,000 points, or 1 when start == stop"));
      }
    }
  }
  return absl::OkStatus();
}

std::vector<double> SweepValues(const SweepAxis& axis) {
  std::vector<double> values;
  if (axis.step) {
    const int n = StepCount(axis);
    // start + i * step rather than a running sum, so no rounding accumulates.
    for (int i = 0; i < n; ++i) values.push_back(axis.start + i * *axis.step);
  } else if (*axis.count == 1) {
    values.push_back(axis.start);
  } else {
    const int n = *axis.count;
    for (int i = 0; i < n; ++i) {
      values.push_back(i == n - 1 ? axis.stop
                                  : axis.start + (axis.stop - axis.start) * i / (n - 1.0));
    }
  }
  return values;
}

absl::StatusOr<std::vector<SweepCandidate>> PlanSweeps(const SweepPlanOptions& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  std::vector<SweepCandidate> candidates;
  std::set<std::string> ids;
  for (std::size_t a = 0; a < options.axes.size(); ++a) {
    const SweepAxis& axis = options.axes[a];
    for (double value : SweepValues(axis)) {
      SweepCandidate candidate;
      candidate.axis = static_cast<int>(a);
      candidate.parameter = axis.parameter;
      candidate.value = value;
      candidate.id = absl::StrFormat("%s=%.10g", axis.parameter, value);
      // Two axes over the same parameter may meet the same value with different holds.
      if (!ids.insert(candidate.id).second) candidate.id = absl::StrCat(candidate.id, "#", a + 1);
      for (const auto& [name, v] : options.nominal) candidate.parameters[name] = v;
      for (const auto& [name, v] : axis.hold) candidate.parameters[name] = v;
      candidate.parameters[axis.parameter] = value;
      candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

absl::StatusOr<Matrix> SweepDecisionMatrix(const SweepTable& table, const std::string& parameter,
                                           std::vector<int>* rows) {
  if (table.values.size() != table.candidates.size()) {
    return absl::InvalidArgumentError("sweep table: one row of values per candidate expected");
  }
  Matrix matrix;
  rows->clear();
  for (std::size_t i = 0; i < table.candidates.size(); ++i) {
    if (!parameter.empty() && table.candidates[i].parameter != parameter) continue;
    if (table.values[i].size() != table.metrics.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "sweep table: candidate ", table.candidates[i].id, " has the wrong number of values"));
    }
    matrix.push_back(table.values[i]);
    rows->push_back(static_cast<int>(i));
  }
  if (matrix.empty()) {
    return absl::NotFoundError(absl::StrCat("sweep table: no candidate sweeps ", parameter));
  }
  return matrix;
}

}  // namespace sprung::analysis
