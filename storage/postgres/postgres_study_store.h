// PostgresStudyStore: the StudyStore every Sprung deployment uses, on PostgreSQL via libpq.
//
// Connect() opens the database, applies the embedded schema migrations (migrations/*.sql,
// serialised across processes by an advisory lock) and returns a store holding a small
// connection pool. Every call leases one connection for its duration; writes run in one
// transaction each. When a call fails because the connection dropped (PostgreSQL restarted,
// network cut) or the server is starting, it is retried from the beginning on a fresh
// connection with exponential back-off, up to Options::max_attempts; then UNAVAILABLE. Retrying
// a whole transaction is safe because every write is idempotent (see study_store.h) - the one
// exception is CreateStudy, whose retry after a lost COMMIT answers ALREADY_EXISTS.
//
//   PostgresStudyStore::Options options;
//   options.pool_size = 8;
//   absl::StatusOr<std::unique_ptr<PostgresStudyStore>> store =
//       PostgresStudyStore::Connect("postgresql://sprung@db:5432/sprung", options);
//
// Thread safety: safe for concurrent use from any number of threads (calls beyond pool_size
// wait for a free connection). docs/storage.md describes the schema and the rules.
#ifndef SPRUNG_STORAGE_POSTGRES_POSTGRES_STUDY_STORE_H_
#define SPRUNG_STORAGE_POSTGRES_POSTGRES_STUDY_STORE_H_

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "absl/functional/function_ref.h"
#include "storage/postgres/connection_pool.h"
#include "storage/study_store.h"

namespace sprung::storage {

class PostgresStudyStore final : public StudyStore {
 public:
  struct Options {
    // Connections kept open at most. More let more threads read and commit at once; each one
    // is a PostgreSQL backend process on the server.
    int pool_size = 4;
    // Per connection attempt (libpq connect_timeout, whole seconds; libpq treats 1 as 2).
    std::chrono::seconds connect_timeout{5};
    // Attempts per call, the first included, when the failure is transient (connection lost,
    // server shutting down or starting, serialization failure, deadlock). 1: no retry.
    int max_attempts = 8;
    // The wait before retry n is initial_backoff * 2^(n-1), at most max_backoff. The defaults
    // ride out about 7 s of outage plus the connect attempts before giving up.
    std::chrono::milliseconds initial_backoff{100};
    std::chrono::milliseconds max_backoff{2000};
    // Apply pending migrations in Connect. When false (a deployment that migrates in a
    // separate step), Connect fails with FAILED_PRECONDITION unless the schema is current.
    bool apply_migrations = true;
    // Evaluations per INSERT statement in CommitGeneration. Bigger batches mean fewer round
    // trips but larger statements; all batches of a commit share one transaction anyway.
    int insert_batch_rows = 5000;
    // Test seam (leave empty in production): called inside CommitGeneration's transaction
    // after each step ("evaluations", "front", "checkpoint"); a non-OK status aborts the
    // transaction and is returned as is (without retry unless it is UNAVAILABLE or ABORTED).
    std::function<absl::Status(std::string_view step)> commit_hook;

    // OK, or INVALID_ARGUMENT naming the offending field.
    absl::Status Validate() const;
  };

  // `conninfo_or_url`: a libpq key/value string ("host=... dbname=...") or a postgresql:// URL.
  // Retries transient connection failures like any call. FAILED_PRECONDITION when the
  // database was migrated by a newer Sprung, or apply_migrations is false and it is behind.
  static absl::StatusOr<std::unique_ptr<PostgresStudyStore>> Connect(
      const std::string& conninfo_or_url, const Options& options);

  // The version (NNN) of the newest migration applied to the database.
  int schema_version() const { return schema_version_; }

  absl::Status CreateStudy(const StudyRecord& study) override;
  absl::StatusOr<StudyRecord> GetStudy(const std::string& id) override;
  absl::StatusOr<std::vector<StudyRecord>> ListStudies(const std::string& owner) override;
  absl::StatusOr<std::vector<StudyRecord>> ListUnfinishedStudies() override;
  absl::Status UpdateStudyState(const std::string& id, StudyState state,
                                const std::string& message) override;
  absl::Status CommitGeneration(const GenerationCommit& commit) override;
  absl::StatusOr<std::optional<CheckpointRecord>> LatestCheckpoint(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<EvaluationRecord>> ListEvaluations(
      const std::string& study_id, const EvaluationFilter& filter) override;
  absl::StatusOr<std::optional<FrontRecord>> GetFront(const std::string& study_id,
                                                      std::optional<int> generation) override;
  absl::Status SaveDecision(const std::string& study_id, const std::string& method,
                            const std::string& spec_json, const std::string& ranking_json) override;
  absl::Status SaveAnalysis(const std::string& study_id, const std::string& kind,
                            const std::string& result_json) override;
  absl::Status SaveLeasedDecision(const Lease& lease, const std::string& method,
                                  const std::string& spec_json,
                                  const std::string& ranking_json) override;
  absl::Status SaveLeasedAnalysis(const Lease& lease, const std::string& kind,
                                  const std::string& result_json) override;
  absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ListAnalyses(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<DecisionRecord>> ListDecisions(const std::string& study_id) override;
  absl::StatusOr<Lease> AcquireLease(const std::string& study_id, const std::string& holder,
                                     std::chrono::milliseconds ttl) override;
  absl::Status UpdateLeasedStudyState(const Lease& lease, StudyState state,
                                      const std::string& message) override;
  absl::StatusOr<Lease> RenewLease(const Lease& lease, std::chrono::milliseconds ttl) override;
  absl::Status ReleaseLease(const Lease& lease) override;
  absl::StatusOr<std::vector<Lease>> ListLeases() override;
  absl::Status AnnounceReplica(const std::string& holder, std::chrono::milliseconds ttl) override;
  absl::Status WithdrawReplica(const std::string& holder) override;
  absl::StatusOr<std::vector<ReplicaRecord>> ListReplicas() override;

 private:
  PostgresStudyStore(const std::string& conninfo, Options options);

  // Runs `body` on a leased connection; on a transient failure runs it again from the start
  // on a fresh connection after a back-off. `what` names the call in the final error.
  absl::Status Run(const char* what, absl::FunctionRef<absl::Status(pg::PgConnection&)> body);
  // Inside a transaction: LeaseLostError unless `lease` is still the study's, holding its row
  // FOR SHARE to the end of the transaction (a takeover waits for it).
  static absl::Status CheckLeaseHeld(pg::PgConnection& conn, const Lease& lease);
  // Run(), in one transaction: `write` only while `lease` is still the study's.
  absl::Status Fenced(const char* what, const Lease& lease,
                      absl::FunctionRef<absl::Status(pg::PgConnection&)> write);
  // NOT_FOUND unless the study exists (for reads whose empty answer would be ambiguous).
  static absl::Status CheckStudyExists(pg::PgConnection& conn, const std::string& id);

  const Options options_;
  std::unique_ptr<pg::ConnectionPool> pool_;
  int schema_version_ = 0;
};

}  // namespace sprung::storage

#endif  // SPRUNG_STORAGE_POSTGRES_POSTGRES_STUDY_STORE_H_
