// PostgresStudyStore's replica announcements (study_store.h, docs/storage.md "Replicas"):
// one statement each, expiry by the database's clock, every call safe to retry.
#include "common/status_macros.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/queries.h"
#include "storage/validation.h"

namespace sprung::storage {

using pg::Param;
using pg::PgConnection;

absl::Status PostgresStudyStore::AnnounceReplica(const std::string& holder,
                                                 std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(holder, ttl));
  return Run("AnnounceReplica", [&](PgConnection& conn) -> absl::Status {
    return conn.Exec(pg::kAnnounceReplica, {Param::Text(holder), Param::Int(ttl.count())})
        .status();
  });
}

absl::Status PostgresStudyStore::WithdrawReplica(const std::string& holder) {
  return Run("WithdrawReplica", [&](PgConnection& conn) -> absl::Status {
    return conn.Exec(pg::kWithdrawReplica, {Param::Text(holder)}).status();
  });
}

absl::StatusOr<std::vector<ReplicaRecord>> PostgresStudyStore::ListReplicas() {
  std::vector<ReplicaRecord> out;
  SPRUNG_RETURN_IF_ERROR(Run("ListReplicas", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(pg::PgResult r, conn.Exec(pg::kListReplicas, {}));
    out.clear();
    for (int i = 0; i < r.rows(); ++i) {
      out.push_back({std::string(r.Text(i, 0)), r.Int(i, 1)});
    }
    return absl::OkStatus();
  }));
  return out;
}

}  // namespace sprung::storage
