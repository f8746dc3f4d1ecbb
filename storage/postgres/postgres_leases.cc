// PostgresStudyStore's leases (study_store.h, docs/storage.md "Leases"): one statement each,
// expiry by the database's clock. Every call is safe to retry: acquiring or renewing again
// gives the same holder and epoch a later expiry, and releasing twice is releasing once.
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "storage/postgres/pg_transaction.h"
#include "storage/postgres/postgres_rows.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/queries.h"
#include "storage/validation.h"

namespace sprung::storage {

using pg::Param;
using pg::PgConnection;

namespace {

absl::StatusOr<std::optional<Lease>> StoredLease(PgConnection& conn, const std::string& study_id) {
  SPRUNG_ASSIGN_OR_RETURN(pg::PgResult r, conn.Exec(pg::kGetLease, {Param::Text(study_id)}));
  if (r.rows() == 0) return std::optional<Lease>();
  return std::optional<Lease>(pg::LeaseFromRow(r, 0));
}

}  // namespace

absl::StatusOr<Lease> PostgresStudyStore::AcquireLease(const std::string& study_id,
                                                       const std::string& holder,
                                                       std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(holder, ttl));
  Lease out;
  SPRUNG_RETURN_IF_ERROR(Run("AcquireLease", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_RETURN_IF_ERROR(CheckStudyExists(conn, study_id));
    // The holder's commit in flight holds the row; waiting for it would stall the caller's
    // other leases (one keeper thread renews them all), so a busy row answers "held".
    pg::Transaction txn(conn);
    SPRUNG_RETURN_IF_ERROR(txn.Begin());
    SPRUNG_RETURN_IF_ERROR(conn.ExecScript("lock_timeout", "SET LOCAL lock_timeout = 250"));
    absl::StatusOr<pg::PgResult> r = conn.Exec(
        pg::kAcquireLease, {Param::Text(study_id), Param::Text(holder), Param::Int(ttl.count())});
    if (r.status().code() == absl::StatusCode::kFailedPrecondition) {
      return absl::FailedPreconditionError(absl::StrCat(
          "study ", study_id, " is being committed by its holder: not taken over now"));
    }
    SPRUNG_RETURN_IF_ERROR(r.status());
    if (r->rows() == 1) {
      out = pg::LeaseFromRow(*r, 0);
      return txn.Commit();
    }
    SPRUNG_RETURN_IF_ERROR(txn.Commit());
    SPRUNG_ASSIGN_OR_RETURN(std::optional<Lease> held, StoredLease(conn, study_id));
    // Gone between the two statements only if it expired meanwhile: the caller may try again.
    if (!held.has_value()) return absl::AbortedError("lease changed while acquiring it");
    return LeaseHeldError(*held);
  }));
  return out;
}

absl::Status PostgresStudyStore::CheckLeaseHeld(PgConnection& conn, const Lease& lease) {
  SPRUNG_ASSIGN_OR_RETURN(pg::PgResult held,
                          conn.Exec(pg::kLeaseForCommit, {Param::Text(lease.study_id)}));
  const std::optional<Lease> stored =
      held.rows() == 1 ? std::optional<Lease>(pg::LeaseFromRow(held, 0)) : std::nullopt;
  if (!SameLease(lease, stored)) return LeaseLostError(lease, stored);
  return absl::OkStatus();
}

absl::Status PostgresStudyStore::Fenced(const char* what, const Lease& lease,
                                        absl::FunctionRef<absl::Status(PgConnection&)> write) {
  return Run(what, [&](PgConnection& conn) -> absl::Status {
    pg::Transaction txn(conn);
    SPRUNG_RETURN_IF_ERROR(txn.Begin());
    SPRUNG_RETURN_IF_ERROR(CheckStudyExists(conn, lease.study_id));
    SPRUNG_RETURN_IF_ERROR(CheckLeaseHeld(conn, lease));
    SPRUNG_RETURN_IF_ERROR(write(conn));
    return txn.Commit();
  });
}

absl::Status PostgresStudyStore::UpdateLeasedStudyState(const Lease& lease, StudyState state,
                                                        const std::string& message) {
  return Fenced("UpdateLeasedStudyState", lease, [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kUpdateStudyState, {Param::Text(lease.study_id),
                                      Param::Text(StudyStateName(state)), Param::Text(message),
                                      Param::Text("true")})
        .status();
  });
}

absl::StatusOr<Lease> PostgresStudyStore::RenewLease(const Lease& mine,
                                                     std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(mine.holder, ttl));
  Lease out;
  SPRUNG_RETURN_IF_ERROR(Run("RenewLease", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(
        pg::PgResult r,
        conn.Exec(pg::kRenewLease, {Param::Text(mine.study_id), Param::Text(mine.holder),
                                    Param::Int(mine.epoch), Param::Int(ttl.count())}));
    if (r.rows() == 1) {
      out = pg::LeaseFromRow(r, 0);
      return absl::OkStatus();
    }
    SPRUNG_ASSIGN_OR_RETURN(std::optional<Lease> stored, StoredLease(conn, mine.study_id));
    return LeaseLostError(mine, stored);
  }));
  return out;
}

absl::Status PostgresStudyStore::ReleaseLease(const Lease& mine) {
  return Run("ReleaseLease", [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kReleaseLease,
              {Param::Text(mine.study_id), Param::Text(mine.holder), Param::Int(mine.epoch)})
        .status();
  });
}

absl::StatusOr<std::vector<Lease>> PostgresStudyStore::ListLeases() {
  std::vector<Lease> out;
  SPRUNG_RETURN_IF_ERROR(Run("ListLeases", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(pg::PgResult r, conn.Exec(pg::kListLeases, {}));
    out.clear();
    for (int i = 0; i < r.rows(); ++i) out.push_back(pg::LeaseFromRow(r, i));
    return absl::OkStatus();
  }));
  return out;
}

}  // namespace sprung::storage
