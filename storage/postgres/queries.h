// Every SQL statement PostgresStudyStore runs, as a named constant with $n parameters.
// Values only ever travel as parameters; nothing here is assembled at run time. The explicit
// casts fix each parameter's type when the statement is prepared.
#ifndef SPRUNG_STORAGE_POSTGRES_QUERIES_H_
#define SPRUNG_STORAGE_POSTGRES_QUERIES_H_

#include "storage/postgres/pg_connection.h"

namespace sprung::storage::pg {

inline constexpr Query kBegin{"begin", "BEGIN"};
inline constexpr Query kCommit{"commit", "COMMIT"};
inline constexpr Query kRollback{"rollback", "ROLLBACK"};

// --- Migrations ------------------------------------------------------------------------------
// Held for the whole migration run: two processes starting at once migrate one after the other.
// The key is an arbitrary constant ("sprung01" as ASCII).
inline constexpr Query kMigrationLock{"migration_lock",
                                      "SELECT pg_advisory_lock(8318274360442302513)"};
inline constexpr Query kMigrationUnlock{"migration_unlock",
                                        "SELECT pg_advisory_unlock(8318274360442302513)"};
inline constexpr Query kCreateMigrationsTable{"create_schema_migrations", R"sql(
CREATE TABLE IF NOT EXISTS schema_migrations (
  version    integer PRIMARY KEY,
  name       text NOT NULL,
  applied_at timestamptz NOT NULL DEFAULT now()
))sql"};
inline constexpr Query kMigrationsTableExists{
    "migrations_table_exists", "SELECT to_regclass('schema_migrations') IS NOT NULL"};
inline constexpr Query kListMigrations{
    "list_migrations", "SELECT version, name FROM schema_migrations ORDER BY version"};
inline constexpr Query kRecordMigration{
    "record_migration",
    "INSERT INTO schema_migrations (version, name) VALUES ($1::integer, $2::text)"};

// --- Studies ---------------------------------------------------------------------------------
// Column list shared by the study SELECTs; StudyFromRow (postgres_rows.cc) reads this order.
#define SPRUNG_STUDY_COLUMNS                                                \
  "id, name, owner, spec, coalesce(spec_json::text, ''), status, message, " \
  "(extract(epoch FROM created_at) * 1000)::bigint, "                       \
  "coalesce((extract(epoch FROM started_at) * 1000)::bigint, 0), "          \
  "coalesce((extract(epoch FROM finished_at) * 1000)::bigint, 0), "         \
  "evaluations_done, evaluations_failed, evaluations_total, last_generation"

inline constexpr Query kInsertStudy{"insert_study", R"sql(
INSERT INTO studies (id, name, owner, spec, spec_json, status, message, evaluations_total)
VALUES ($1::text, $2::text, $3::text, $4::bytea, $5::jsonb, $6::text, $7::text, $8::bigint)
ON CONFLICT (id) DO NOTHING)sql"};
inline constexpr Query kGetStudy{
    "get_study", "SELECT " SPRUNG_STUDY_COLUMNS " FROM studies WHERE id = $1::text"};
inline constexpr Query kListStudies{"list_studies",
                                    "SELECT " SPRUNG_STUDY_COLUMNS
                                    " FROM studies WHERE $1::text = '' OR owner = $1::text"
                                    " ORDER BY created_seq DESC"};
inline constexpr Query kListUnfinishedStudies{
    "list_unfinished_studies", "SELECT " SPRUNG_STUDY_COLUMNS
                               " FROM studies WHERE status IN ('pending', 'running', 'waiting')"
                               " ORDER BY created_seq"};
// started_at: the first time the study runs. finished_at: when it enters a terminal state,
// cleared when it leaves one (a resumed study is not finished).
// $4 true: a leased write (UpdateLeasedStudyState, a fenced commit's state change), which
// never moves a study out of an ended state.
inline constexpr Query kUpdateStudyState{"update_study_state", R"sql(
UPDATE studies SET
  status = $2::text,
  message = $3::text,
  started_at = CASE WHEN $2::text = 'running' THEN coalesce(started_at, now())
                    ELSE started_at END,
  finished_at = CASE WHEN $2::text IN ('completed', 'failed', 'cancelled')
                     THEN coalesce(finished_at, now()) ELSE NULL END
WHERE id = $1::text
  AND NOT ($4::boolean AND status IN ('completed', 'failed', 'cancelled')))sql"};
inline constexpr Query kStudyExists{"study_exists", "SELECT 1 FROM studies WHERE id = $1::text"};

// --- CommitGeneration ------------------------------------------------------------------------
// First statement of the commit: serialises commits of one study (no deadlocks between
// overlapping retries) and tells an unknown study from a failed insert.
inline constexpr Query kLockStudy{"lock_study",
                                  "SELECT 1 FROM studies WHERE id = $1::text FOR UPDATE"};
// Many evaluations in one statement: one array per column, unnest()ed into rows. Rows already
// stored are skipped (a retried commit), and the study's counters grow by what was inserted.
// Per-row arrays and maps travel as text inside a text[] and are cast per row. $13 holds NULL
// for rows without a step, $14 / $15 for rows without a prediction.
inline constexpr Query kInsertEvaluations{"insert_evaluations", R"sql(
WITH input AS (
  SELECT * FROM unnest($2::bigint[], $3::integer[], $4::integer[], $5::text[], $6::text[],
                       $7::text[], $8::text[], $9::text[], $10::text[], $11::text[],
                       $12::float8[], $13::integer[], $14::text[], $15::text[])
    AS t(eval_id, generation, island, params, objectives, constraints, metrics, status,
         error, worker, sim_ms, step, predicted_mean, predicted_sd)
), inserted AS (
  INSERT INTO evaluations (study_id, eval_id, generation, island, params, objectives,
                           constraints, metrics, status, error, worker, sim_ms, step,
                           predicted_mean, predicted_sd)
  SELECT $1::text, eval_id, generation, island, params::jsonb, objectives::float8[],
         constraints::float8[], metrics::jsonb, status, error, worker, sim_ms, step,
         predicted_mean::float8[], predicted_sd::float8[]
  FROM input ORDER BY eval_id
  ON CONFLICT (study_id, eval_id) DO NOTHING
  RETURNING status
)
UPDATE studies SET
  evaluations_done = evaluations_done + (SELECT count(*) FROM inserted),
  evaluations_failed = evaluations_failed + (SELECT count(*) FROM inserted WHERE status <> 'ok')
WHERE id = $1::text)sql"};
inline constexpr Query kAdvanceGeneration{
    "advance_generation",
    "UPDATE studies SET last_generation = greatest(last_generation, $2::integer)"
    " WHERE id = $1::text"};
inline constexpr Query kUpsertFront{"upsert_front", R"sql(
INSERT INTO fronts (study_id, generation, eval_ids, hypervolume)
VALUES ($1::text, $2::integer, $3::bigint[], $4::float8)
ON CONFLICT (study_id, generation) DO UPDATE
  SET eval_ids = EXCLUDED.eval_ids, hypervolume = EXCLUDED.hypervolume, created_at = now())sql"};
inline constexpr Query kUpsertCheckpoint{"upsert_checkpoint", R"sql(
INSERT INTO checkpoints (study_id, generation, state)
VALUES ($1::text, $2::integer, $3::bytea)
ON CONFLICT (study_id, generation) DO UPDATE
  SET state = EXCLUDED.state, created_at = now())sql"};

// --- Leases (docs/storage.md) -----------------------------------------------------------------
// Expiry is by the database's clock, so replicas' clocks never need to agree. A lease is taken
// when there is none, it has expired, or the holder already has it (then only renewed).
#define SPRUNG_LEASE_COLUMNS \
  "study_id, holder, epoch, (extract(epoch FROM expires_at) * 1000)::bigint"
inline constexpr Query kAcquireLease{"acquire_lease", R"sql(
INSERT INTO study_leases AS l (study_id, holder, epoch, expires_at)
VALUES ($1::text, $2::text, 1, now() + $3::bigint * interval '1 millisecond')
ON CONFLICT (study_id) DO UPDATE SET
  epoch = CASE WHEN l.holder = EXCLUDED.holder THEN l.epoch ELSE l.epoch + 1 END,
  holder = EXCLUDED.holder,
  expires_at = EXCLUDED.expires_at
WHERE l.holder = EXCLUDED.holder OR l.expires_at <= now()
RETURNING )sql" SPRUNG_LEASE_COLUMNS};
inline constexpr Query kRenewLease{"renew_lease", R"sql(
UPDATE study_leases SET expires_at = now() + $4::bigint * interval '1 millisecond'
WHERE study_id = $1::text AND holder = $2::text AND epoch = $3::bigint
RETURNING )sql" SPRUNG_LEASE_COLUMNS};
inline constexpr Query kReleaseLease{"release_lease", R"sql(
UPDATE study_leases SET expires_at = least(expires_at, now())
WHERE study_id = $1::text AND holder = $2::text AND epoch = $3::bigint)sql"};
inline constexpr Query kGetLease{
    "get_lease", "SELECT " SPRUNG_LEASE_COLUMNS " FROM study_leases WHERE study_id = $1::text"};
// Inside a fenced write (CommitGeneration, UpdateLeasedStudyState): the row is held FOR SHARE
// until the write ends, so a takeover (which updates it) waits for it, and the new holder
// then reads what was written.
inline constexpr Query kLeaseForCommit{
    "lease_for_commit", "SELECT " SPRUNG_LEASE_COLUMNS
                        " FROM study_leases WHERE study_id = $1::text FOR SHARE"};
inline constexpr Query kListLeases{
    "list_leases", "SELECT " SPRUNG_LEASE_COLUMNS " FROM study_leases ORDER BY study_id"};
#undef SPRUNG_LEASE_COLUMNS
// Replicas: an announcement lives `ttl` by the database's clock, as a lease does.
inline constexpr Query kAnnounceReplica{"announce_replica", R"sql(
INSERT INTO coordinator_replicas (holder, expires_at)
VALUES ($1::text, now() + $2::bigint * interval '1 millisecond')
ON CONFLICT (holder) DO UPDATE SET expires_at = EXCLUDED.expires_at)sql"};
inline constexpr Query kWithdrawReplica{
    "withdraw_replica", "DELETE FROM coordinator_replicas WHERE holder = $1::text"};
inline constexpr Query kListReplicas{
    "list_replicas",
    "SELECT holder, (extract(epoch FROM expires_at) * 1000)::bigint FROM coordinator_replicas"
    " WHERE expires_at > now() ORDER BY holder"};

// --- Reads -----------------------------------------------------------------------------------
inline constexpr Query kLatestCheckpoint{
    "latest_checkpoint",
    "SELECT generation, state FROM checkpoints WHERE study_id = $1::text"
    " ORDER BY generation DESC LIMIT 1"};
// A NULL $2 / $3 means "any"; a NULL $5 means no limit.
inline constexpr Query kListEvaluations{"list_evaluations", R"sql(
SELECT eval_id, generation, island, params::text, objectives::text, constraints::text,
       metrics::text, status, error, worker, sim_ms,
       (extract(epoch FROM created_at) * 1000)::bigint, step, predicted_mean::text,
       predicted_sd::text
FROM evaluations
WHERE study_id = $1::text
  AND ($2::integer IS NULL OR generation = $2::integer)
  AND ($3::text IS NULL OR status = $3::text)
  AND eval_id > $4::bigint
ORDER BY eval_id
LIMIT $5::bigint)sql"};
inline constexpr Query kLatestFront{
    "latest_front",
    "SELECT generation, eval_ids::text, hypervolume FROM fronts WHERE study_id = $1::text"
    " ORDER BY generation DESC LIMIT 1"};
inline constexpr Query kFrontOfGeneration{
    "front_of_generation",
    "SELECT generation, eval_ids::text, hypervolume FROM fronts"
    " WHERE study_id = $1::text AND generation = $2::integer"};

// --- Decisions and analyses ------------------------------------------------------------------
inline constexpr Query kInsertDecision{"insert_decision",
                                       "INSERT INTO decisions (study_id, method, spec, ranking)"
                                       " VALUES ($1::text, $2::text, $3::jsonb, $4::jsonb)"};
inline constexpr Query kInsertAnalysis{
    "insert_analysis",
    "INSERT INTO analyses (study_id, kind, result) VALUES ($1::text, $2::text, $3::jsonb)"};
inline constexpr Query kListAnalyses{
    "list_analyses",
    "SELECT kind, result::text FROM analyses WHERE study_id = $1::text ORDER BY id"};
inline constexpr Query kListDecisions{
    "list_decisions",
    "SELECT method, spec::text, ranking::text FROM decisions WHERE study_id = $1::text"
    " ORDER BY id"};

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_QUERIES_H_
