#include "storage/postgres/postgres_study_store.h"

#include <algorithm>
#include <thread>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "storage/postgres/migrations.h"
#include "storage/postgres/postgres_rows.h"
#include "storage/postgres/queries.h"
#include "storage/validation.h"

namespace sprung::storage {

using pg::Param;
using pg::PgConnection;
using pg::PgResult;

absl::Status PostgresStudyStore::Options::Validate() const {
  auto bad = [](const char* field, const char* rule) {
    return absl::InvalidArgumentError(
        absl::StrCat("PostgresStudyStore::Options::", field, " ", rule));
  };
  if (pool_size < 1) return bad("pool_size", "must be at least 1");
  if (connect_timeout.count() < 1) return bad("connect_timeout", "must be at least 1 s");
  if (max_attempts < 1) return bad("max_attempts", "must be at least 1");
  if (initial_backoff.count() < 0) return bad("initial_backoff", "must not be negative");
  if (max_backoff < initial_backoff) return bad("max_backoff", "must be >= initial_backoff");
  if (insert_batch_rows < 1) return bad("insert_batch_rows", "must be at least 1");
  return absl::OkStatus();
}

PostgresStudyStore::PostgresStudyStore(const std::string& conninfo, Options options)
    : options_(std::move(options)),
      pool_(std::make_unique<pg::ConnectionPool>(conninfo, options_.pool_size,
                                                 options_.connect_timeout)) {}

absl::StatusOr<std::unique_ptr<PostgresStudyStore>> PostgresStudyStore::Connect(
    const std::string& conninfo_or_url, const Options& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  std::unique_ptr<PostgresStudyStore> store(new PostgresStudyStore(conninfo_or_url, options));
  SPRUNG_RETURN_IF_ERROR(store->Run("Connect", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(int version, options.apply_migrations ? pg::ApplyMigrations(conn)
                                                                  : pg::CheckSchemaIsCurrent(conn));
    store->schema_version_ = version;
    return absl::OkStatus();
  }));
  return store;
}

absl::Status PostgresStudyStore::Run(const char* what,
                                     absl::FunctionRef<absl::Status(PgConnection&)> body) {
  absl::Status last;
  std::chrono::milliseconds backoff = options_.initial_backoff;
  for (int attempt = 1; attempt <= options_.max_attempts; ++attempt) {
    if (attempt > 1) {
      std::this_thread::sleep_for(backoff);
      backoff = std::min(options_.max_backoff, backoff * 2);
    }
    absl::StatusOr<pg::ConnectionPool::Lease> lease = pool_->Acquire();
    if (!lease.ok()) {
      last = lease.status();
      if (!pg::IsTransient(last)) return last;
      continue;
    }
    last = body(**lease);
    if (last.ok() || !pg::IsTransient(last)) return last;
    if (last.code() == absl::StatusCode::kUnavailable) {
      // This connection is suspect, and after a server restart the idle ones are dead too.
      lease->Discard();
      pool_->DiscardIdle();
    }
  }
  return absl::UnavailableError(absl::StrCat(what, ": PostgreSQL unavailable after ",
                                             options_.max_attempts, " attempts: ", last.message()));
}

absl::Status PostgresStudyStore::CheckStudyExists(PgConnection& conn, const std::string& id) {
  SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kStudyExists, {Param::Text(id)}));
  if (rows.rows() == 0) return absl::NotFoundError(absl::StrCat("no study \"", id, "\""));
  return absl::OkStatus();
}

absl::Status PostgresStudyStore::CreateStudy(const StudyRecord& study) {
  SPRUNG_RETURN_IF_ERROR(ValidateNewStudy(study));
  return Run("CreateStudy", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(
        PgResult result,
        conn.Exec(pg::kInsertStudy,
                  {Param::Text(study.id), Param::Text(study.name), Param::Text(study.owner),
                   Param::Bytes(study.spec),
                   study.spec_json.empty() ? Param::Null() : Param::Text(study.spec_json),
                   Param::Text(StudyStateName(study.state)), Param::Text(study.message),
                   Param::Int(study.evaluations_total)}));
    if (result.affected() == 0) {
      return absl::AlreadyExistsError(absl::StrCat("study \"", study.id, "\" already exists"));
    }
    return absl::OkStatus();
  });
}

absl::StatusOr<StudyRecord> PostgresStudyStore::GetStudy(const std::string& id) {
  StudyRecord study;
  SPRUNG_RETURN_IF_ERROR(Run("GetStudy", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kGetStudy, {Param::Text(id)}));
    if (rows.rows() == 0) return absl::NotFoundError(absl::StrCat("no study \"", id, "\""));
    SPRUNG_ASSIGN_OR_RETURN(study, pg::StudyFromRow(rows, 0));
    return absl::OkStatus();
  }));
  return study;
}

namespace {

absl::Status StudiesFromRows(const PgResult& rows, std::vector<StudyRecord>* out) {
  out->clear();
  for (int i = 0; i < rows.rows(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(StudyRecord study, pg::StudyFromRow(rows, i));
    out->push_back(std::move(study));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<StudyRecord>> PostgresStudyStore::ListStudies(const std::string& owner) {
  std::vector<StudyRecord> studies;
  SPRUNG_RETURN_IF_ERROR(Run("ListStudies", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kListStudies, {Param::Text(owner)}));
    return StudiesFromRows(rows, &studies);
  }));
  return studies;
}

absl::StatusOr<std::vector<StudyRecord>> PostgresStudyStore::ListUnfinishedStudies() {
  std::vector<StudyRecord> studies;
  SPRUNG_RETURN_IF_ERROR(Run("ListUnfinishedStudies", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kListUnfinishedStudies));
    return StudiesFromRows(rows, &studies);
  }));
  return studies;
}

absl::Status PostgresStudyStore::UpdateStudyState(const std::string& id, StudyState state,
                                                  const std::string& message) {
  return Run("UpdateStudyState", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(
        PgResult result,
        conn.Exec(pg::kUpdateStudyState, {Param::Text(id), Param::Text(StudyStateName(state)),
                                          Param::Text(message), Param::Text("false")}));
    if (result.affected() == 0) return absl::NotFoundError(absl::StrCat("no study \"", id, "\""));
    return absl::OkStatus();
  });
}

absl::StatusOr<std::optional<CheckpointRecord>> PostgresStudyStore::LatestCheckpoint(
    const std::string& study_id) {
  std::optional<CheckpointRecord> checkpoint;
  SPRUNG_RETURN_IF_ERROR(Run("LatestCheckpoint", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows,
                            conn.Exec(pg::kLatestCheckpoint, {Param::Text(study_id)}));
    if (rows.rows() == 0) return CheckStudyExists(conn, study_id);
    checkpoint = CheckpointRecord{static_cast<int>(rows.Int(0, 0)), rows.Bytes(0, 1)};
    return absl::OkStatus();
  }));
  return checkpoint;
}

absl::StatusOr<std::vector<EvaluationRecord>> PostgresStudyStore::ListEvaluations(
    const std::string& study_id, const EvaluationFilter& filter) {
  if (filter.limit < 0) return absl::InvalidArgumentError("EvaluationFilter.limit must be >= 0");
  std::vector<EvaluationRecord> evaluations;
  SPRUNG_RETURN_IF_ERROR(Run("ListEvaluations", [&](PgConnection& conn) -> absl::Status {
    evaluations.clear();
    SPRUNG_ASSIGN_OR_RETURN(
        PgResult rows,
        conn.Exec(pg::kListEvaluations,
                  {Param::Text(study_id),
                   filter.generation ? Param::Int(*filter.generation) : Param::Null(),
                   filter.status ? Param::Text(*filter.status) : Param::Null(),
                   Param::Int(filter.after_eval_id),
                   filter.limit > 0 ? Param::Int(filter.limit) : Param::Null()}));
    if (rows.rows() == 0) return CheckStudyExists(conn, study_id);
    evaluations.reserve(rows.rows());
    for (int i = 0; i < rows.rows(); ++i) {
      SPRUNG_ASSIGN_OR_RETURN(EvaluationRecord e, pg::EvaluationFromRow(rows, i));
      evaluations.push_back(std::move(e));
    }
    return absl::OkStatus();
  }));
  return evaluations;
}

absl::StatusOr<std::optional<FrontRecord>> PostgresStudyStore::GetFront(
    const std::string& study_id, std::optional<int> generation) {
  std::optional<FrontRecord> front;
  SPRUNG_RETURN_IF_ERROR(Run("GetFront", [&](PgConnection& conn) -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(
        PgResult rows,
        generation.has_value()
            ? conn.Exec(pg::kFrontOfGeneration, {Param::Text(study_id), Param::Int(*generation)})
            : conn.Exec(pg::kLatestFront, {Param::Text(study_id)}));
    if (rows.rows() == 0) return CheckStudyExists(conn, study_id);
    SPRUNG_ASSIGN_OR_RETURN(front, pg::FrontFromRow(rows, 0));
    return absl::OkStatus();
  }));
  return front;
}

absl::Status PostgresStudyStore::SaveDecision(const std::string& study_id,
                                              const std::string& method,
                                              const std::string& spec_json,
                                              const std::string& ranking_json) {
  // Not idempotent (each call adds a row); a retry after a lost COMMIT may add it twice,
  // which for a log of decisions is harmless.
  return Run("SaveDecision", [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kInsertDecision, {Param::Text(study_id), Param::Text(method),
                                    Param::Text(spec_json), Param::Text(ranking_json)})
        .status();
  });
}

absl::Status PostgresStudyStore::SaveAnalysis(const std::string& study_id, const std::string& kind,
                                              const std::string& result_json) {
  return Run("SaveAnalysis", [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kInsertAnalysis,
              {Param::Text(study_id), Param::Text(kind), Param::Text(result_json)})
        .status();
  });
}

absl::Status PostgresStudyStore::SaveLeasedDecision(const Lease& lease, const std::string& method,
                                                    const std::string& spec_json,
                                                    const std::string& ranking_json) {
  return Fenced("SaveLeasedDecision", lease, [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kInsertDecision, {Param::Text(lease.study_id), Param::Text(method),
                                    Param::Text(spec_json), Param::Text(ranking_json)})
        .status();
  });
}

absl::Status PostgresStudyStore::SaveLeasedAnalysis(const Lease& lease, const std::string& kind,
                                                    const std::string& result_json) {
  return Fenced("SaveLeasedAnalysis", lease, [&](PgConnection& conn) -> absl::Status {
    return conn
        .Exec(pg::kInsertAnalysis,
              {Param::Text(lease.study_id), Param::Text(kind), Param::Text(result_json)})
        .status();
  });
}

absl::StatusOr<std::vector<std::pair<std::string, std::string>>> PostgresStudyStore::ListAnalyses(
    const std::string& study_id) {
  std::vector<std::pair<std::string, std::string>> analyses;
  SPRUNG_RETURN_IF_ERROR(Run("ListAnalyses", [&](PgConnection& conn) -> absl::Status {
    analyses.clear();
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kListAnalyses, {Param::Text(study_id)}));
    if (rows.rows() == 0) return CheckStudyExists(conn, study_id);
    for (int i = 0; i < rows.rows(); ++i) {
      analyses.emplace_back(std::string(rows.Text(i, 0)), std::string(rows.Text(i, 1)));
    }
    return absl::OkStatus();
  }));
  return analyses;
}

absl::StatusOr<std::vector<DecisionRecord>> PostgresStudyStore::ListDecisions(
    const std::string& study_id) {
  std::vector<DecisionRecord> decisions;
  SPRUNG_RETURN_IF_ERROR(Run("ListDecisions", [&](PgConnection& conn) -> absl::Status {
    decisions.clear();
    SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(pg::kListDecisions, {Param::Text(study_id)}));
    if (rows.rows() == 0) return CheckStudyExists(conn, study_id);
    for (int i = 0; i < rows.rows(); ++i) {
      decisions.push_back({std::string(rows.Text(i, 0)), std::string(rows.Text(i, 1)),
                           std::string(rows.Text(i, 2))});
    }
    return absl::OkStatus();
  }));
  return decisions;
}

}  // namespace sprung::storage
