#include "coordinator/study/fenced_writes.h"

namespace sprung::coordinator {

absl::Status SaveRunAnalysis(storage::StudyStore& store, const std::string& study_id,
                             const std::optional<storage::Lease>& lease, const std::string& kind,
                             const std::string& result_json) {
  if (lease.has_value()) return store.SaveLeasedAnalysis(*lease, kind, result_json);
  return store.SaveAnalysis(study_id, kind, result_json);
}

absl::Status SaveRunDecision(storage::StudyStore& store, const std::string& study_id,
                             const std::optional<storage::Lease>& lease,
                             const std::string& method, const std::string& spec_json,
                             const std::string& ranking_json) {
  if (lease.has_value()) return store.SaveLeasedDecision(*lease, method, spec_json, ranking_json);
  return store.SaveDecision(study_id, method, spec_json, ranking_json);
}

}  // namespace sprung::coordinator
