// Input checks every StudyStore implementation applies before writing, so that the PostgreSQL
// store and the in-memory fake refuse the same things with the same messages.
#ifndef SPRUNG_STORAGE_VALIDATION_H_
#define SPRUNG_STORAGE_VALIDATION_H_

#include <chrono>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "storage/study_store.h"

namespace sprung::storage {

// INVALID_ARGUMENT when the id is empty.
absl::Status ValidateNewStudy(const StudyRecord& study);

// INVALID_ARGUMENT when the study id is empty, the generation negative, the front's or the
// checkpoint's generation (either when present) differs from the commit's, or two evaluations
// share an eval_id.
absl::Status ValidateGenerationCommit(const GenerationCommit& commit);

// INVALID_ARGUMENT naming `status` when filter.status is set and not "ok", "invalid" or
// "failed" (with the nearest of them), so a misspelt filter is refused rather than matching
// nothing.
absl::Status ValidateEvaluationFilter(const EvaluationFilter& filter);

// Leases: the checks and the errors both stores give.
// INVALID_ARGUMENT for an empty holder or a ttl <= 0.
absl::Status ValidateLeaseRequest(const std::string& holder, std::chrono::milliseconds ttl);
// FAILED_PRECONDITION "study S is leased to B (epoch N) until 2026-...Z".
absl::Status LeaseHeldError(const Lease& current);
// True when `stored` is `mine`: the same study, holder and epoch.
bool SameLease(const Lease& mine, const std::optional<Lease>& stored);
// FAILED_PRECONDITION "lease lost: study S is now leased to B (epoch N); this holder A had
// epoch M", or "... has no lease" when `stored` is unset.
absl::Status LeaseLostError(const Lease& mine, const std::optional<Lease>& stored);
// Completed, failed or cancelled: the states a leased write never leaves.
bool StudyEnded(StudyState state);
// True for a LeaseLostError, however many layers passed it on unchanged.
bool IsLeaseLost(const absl::Status& status);

}  // namespace sprung::storage

#endif  // SPRUNG_STORAGE_VALIDATION_H_
