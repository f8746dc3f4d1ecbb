#include "coordinator/service/warm_start_check.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"

namespace sprung::coordinator {

absl::Status CheckWarmStart(const v1::StudySpec& spec, const StudyLookup& lookup) {
  if (!spec.algorithm().has_bayesian()) return absl::OkStatus();
  const auto& ids = spec.algorithm().bayesian().warm_start();
  std::set<std::string> seen;
  int64_t evaluations = 0;
  for (int i = 0; i < ids.size(); ++i) {
    const std::string field = absl::StrCat("algorithm.bayesian.warm_start[", i, "]");
    const std::string& id = ids[i];
    if (id.empty()) return FieldError(field, "a study id is required");
    if (!seen.insert(id).second) return FieldError(field, absl::StrCat("'", id, "' is listed twice"));
    absl::StatusOr<storage::StudyRecord> record = lookup(id);
    if (absl::IsNotFound(record.status())) {
      return FieldError(field, absl::StrCat("no study '", id, "'"));
    }
    if (!record.ok()) return record.status();
    const storage::StudyState state = record->state;
    if (state != storage::StudyState::kCompleted && state != storage::StudyState::kCancelled &&
        state != storage::StudyState::kFailed) {
      return FieldError(field, absl::StrCat("study '", id, "' is ", StudyStateName(state),
                                            "; a warm start reads finished studies only"));
    }
    evaluations += record->evaluations_done;
    if (evaluations > kMaxWarmStartEvaluations) {
      return FieldError(field, absl::StrCat("the studies listed so far hold ", evaluations,
                                            " evaluations, over the limit of ",
                                            kMaxWarmStartEvaluations));
    }
    v1::StudySpec earlier;
    if (!earlier.ParseFromString(record->spec)) {
      return absl::InternalError(absl::StrCat(field, ": the stored spec of '", id,
                                              "' cannot be read"));
    }
    std::set<std::string> variables, recorded;
    for (const auto& v : earlier.variables()) variables.insert(v.name());
    for (const auto& o : earlier.objectives()) recorded.insert(o.name());
    for (const auto& c : earlier.constraints()) recorded.insert(c.name());
    for (const auto& m : earlier.metrics()) recorded.insert(m.name());
    for (const auto& v : spec.variables()) {
      if (!variables.count(v.name())) {
        return FieldError(field, absl::StrCat("study '", id, "' has no variable '", v.name(),
                                              "'"));
      }
    }
    auto check_recorded = [&](const std::string& name) -> absl::Status {
      if (recorded.count(name)) return absl::OkStatus();
      return FieldError(field, absl::StrCat("study '", id, "' recorded no objective, "
                                            "constraint or metric '", name, "'"));
    };
    for (const auto& o : spec.objectives()) {
      if (absl::Status s = check_recorded(o.name()); !s.ok()) return s;
    }
    for (const auto& c : spec.constraints()) {
      if (absl::Status s = check_recorded(c.name()); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
