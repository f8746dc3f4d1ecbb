#include "coordinator/algorithms/batch.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace sprung::coordinator {

absl::StatusOr<std::vector<const PointResult*>> MatchResults(
    const std::vector<CandidatePoint>& batch, const std::vector<PointResult>& results,
    const Problem& problem) {
  if (batch.empty()) {
    return absl::InvalidArgumentError("Tell: there is no outstanding batch (call Ask first)");
  }
  const int64_t first = batch.front().id;
  const int64_t last = batch.back().id;
  std::vector<const PointResult*> matched(batch.size(), nullptr);
  for (const PointResult& r : results) {
    if (r.id < first || r.id > last) {
      return absl::InvalidArgumentError(absl::StrCat("Tell: result id ", r.id,
                                                     " is not in the outstanding batch (ids ",
                                                     first, "..", last, ")"));
    }
    const size_t slot = static_cast<size_t>(r.id - first);
    if (matched[slot] != nullptr) {
      return absl::InvalidArgumentError(absl::StrCat("Tell: result id ", r.id, " is repeated"));
    }
    if (r.ok) {
      if (static_cast<int>(r.objectives.size()) != problem.num_objectives) {
        return absl::InvalidArgumentError(
            absl::StrCat("Tell: result id ", r.id, " has ", r.objectives.size(),
                         " objectives, the problem has ", problem.num_objectives));
      }
      if (static_cast<int>(r.violations.size()) != problem.num_constraints) {
        return absl::InvalidArgumentError(
            absl::StrCat("Tell: result id ", r.id, " has ", r.violations.size(),
                         " violations, the problem has ", problem.num_constraints, " constraints"));
      }
      for (size_t i = 0; i < r.violations.size(); ++i) {
        if (r.violations[i] < 0.0) {
          return absl::InvalidArgumentError(
              absl::StrCat("Tell: result id ", r.id, " violations[", i, "] = ", r.violations[i],
                           " is negative (violations are >= 0, 0 = satisfied)"));
        }
      }
    }
    matched[slot] = &r;
  }
  for (size_t slot = 0; slot < matched.size(); ++slot) {
    if (matched[slot] == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("Tell: no result for id ", batch[slot].id, " (", results.size(),
                       " results for a batch of ", batch.size(), ")"));
    }
  }
  return matched;
}

Individual MakeIndividual(const CandidatePoint& candidate, const PointResult& result) {
  Individual ind;
  ind.id = candidate.id;
  ind.island = candidate.island;
  ind.x = candidate.x;
  ind.ok = result.ok;
  if (!result.ok) return ind;
  ind.objectives = result.objectives;
  ind.violations = result.violations;
  for (double f : ind.objectives) {
    if (!std::isfinite(f)) ind.ok = false;
  }
  for (double v : ind.violations) {
    if (!std::isfinite(v)) ind.ok = false;
    ind.total_violation += v;
  }
  if (!ind.ok) {
    ind.objectives.clear();
    ind.violations.clear();
    ind.total_violation = 0.0;
  }
  return ind;
}

}  // namespace sprung::coordinator
