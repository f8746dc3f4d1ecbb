// The closing writes of a run (analyses, decisions), fenced by the run's lease when it has
// one, so a replica that lost the study (paused past its lease, then woken) cannot store
// them beside the new holder's. Without a lease (one coordinator), plain writes.
#ifndef SPRUNG_COORDINATOR_STUDY_FENCED_WRITES_H_
#define SPRUNG_COORDINATOR_STUDY_FENCED_WRITES_H_

#include <optional>
#include <string>

#include "absl/status/status.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

absl::Status SaveRunAnalysis(storage::StudyStore& store, const std::string& study_id,
                             const std::optional<storage::Lease>& lease, const std::string& kind,
                             const std::string& result_json);

absl::Status SaveRunDecision(storage::StudyStore& store, const std::string& study_id,
                             const std::optional<storage::Lease>& lease,
                             const std::string& method, const std::string& spec_json,
                             const std::string& ranking_json);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_FENCED_WRITES_H_
