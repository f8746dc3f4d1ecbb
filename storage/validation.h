// Input checks every StudyStore implementation applies before writing, so that the PostgreSQL
// store and the in-memory fake refuse the same things with the same messages.
#ifndef SPRUNG_STORAGE_VALIDATION_H_
#define SPRUNG_STORAGE_VALIDATION_H_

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

}  // namespace sprung::storage

#endif  // SPRUNG_STORAGE_VALIDATION_H_
