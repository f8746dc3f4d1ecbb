// Reading store records out of result rows, in the column order of the SELECTs in queries.h.
#ifndef SPRUNG_STORAGE_POSTGRES_POSTGRES_ROWS_H_
#define SPRUNG_STORAGE_POSTGRES_POSTGRES_ROWS_H_

#include "absl/status/statusor.h"
#include "storage/postgres/pg_connection.h"
#include "storage/study_store.h"

namespace sprung::storage::pg {

// SPRUNG_STUDY_COLUMNS.
absl::StatusOr<StudyRecord> StudyFromRow(const PgResult& result, int row);
// kListEvaluations.
absl::StatusOr<EvaluationRecord> EvaluationFromRow(const PgResult& result, int row);
// kLatestFront / kFrontOfGeneration.
absl::StatusOr<FrontRecord> FrontFromRow(const PgResult& result, int row);
// SPRUNG_LEASE_COLUMNS (the lease queries).
Lease LeaseFromRow(const PgResult& result, int row);

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_POSTGRES_ROWS_H_
