// PostgresStudyStore::CommitGeneration: a generation's evaluations, front and checkpoint (each
// when given) in one transaction, evaluations sent as column arrays (one statement per
// insert_batch_rows rows) rather than one round trip per row.
#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "storage/postgres/pg_codec.h"
#include "storage/postgres/pg_transaction.h"
#include "storage/postgres/postgres_rows.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/queries.h"
#include "storage/validation.h"

namespace sprung::storage {
namespace {

using pg::Param;
using pg::PgConnection;

// The parameters of one kInsertEvaluations statement, encoded once before the transaction so
// that a retry does not encode again and an encoding error never reaches the database.
absl::StatusOr<std::vector<Param>> EncodeBatch(const std::string& study_id,
                                               const std::vector<EvaluationRecord>& all,
                                               size_t begin, size_t end) {
  std::vector<int64_t> ids;
  std::vector<int64_t> generations;
  std::vector<int64_t> islands;
  std::vector<double> sim_ms;
  std::vector<std::optional<std::string>> params, objectives, constraints, metrics, status, error,
      worker, steps, predicted_mean, predicted_sd;  // NULL elements where there is none
  for (size_t i = begin; i < end; ++i) {
    const EvaluationRecord& e = all[i];
    ids.push_back(e.eval_id);
    generations.push_back(e.generation);
    islands.push_back(e.island);
    sim_ms.push_back(e.sim_ms);
    SPRUNG_ASSIGN_OR_RETURN(std::string params_json, pg::DoubleMapToJson(e.params));
    SPRUNG_ASSIGN_OR_RETURN(std::string metrics_json, pg::DoubleMapToJson(e.metrics));
    params.emplace_back(std::move(params_json));
    metrics.emplace_back(std::move(metrics_json));
    objectives.emplace_back(pg::Float8ArrayLiteral(e.objectives));
    constraints.emplace_back(pg::Float8ArrayLiteral(e.constraints));
    status.emplace_back(e.status);
    error.emplace_back(e.error);
    worker.emplace_back(e.worker);
    steps.push_back(e.step.has_value() ? std::optional<std::string>(absl::StrCat(*e.step))
                                       : std::nullopt);
    if (e.prediction.has_value()) {
      predicted_mean.emplace_back(pg::Float8ArrayLiteral(e.prediction->mean));
      predicted_sd.emplace_back(pg::Float8ArrayLiteral(e.prediction->sd));
    } else {
      predicted_mean.emplace_back(std::nullopt);
      predicted_sd.emplace_back(std::nullopt);
    }
  }
  return std::vector<Param>{
      Param::Text(study_id),
      Param::Text(pg::Int64ArrayLiteral(ids)),
      Param::Text(pg::Int64ArrayLiteral(generations)),
      Param::Text(pg::Int64ArrayLiteral(islands)),
      Param::Text(pg::TextArrayLiteral(params)),
      Param::Text(pg::TextArrayLiteral(objectives)),
      Param::Text(pg::TextArrayLiteral(constraints)),
      Param::Text(pg::TextArrayLiteral(metrics)),
      Param::Text(pg::TextArrayLiteral(status)),
      Param::Text(pg::TextArrayLiteral(error)),
      Param::Text(pg::TextArrayLiteral(worker)),
      Param::Text(pg::Float8ArrayLiteral(sim_ms)),
      Param::Text(pg::TextArrayLiteral(steps)),  // '{"3",NULL}' reads as integer[] too
      Param::Text(pg::TextArrayLiteral(predicted_mean)),
      Param::Text(pg::TextArrayLiteral(predicted_sd)),
  };
}

}  // namespace

absl::Status PostgresStudyStore::CommitGeneration(const GenerationCommit& commit) {
  SPRUNG_RETURN_IF_ERROR(ValidateGenerationCommit(commit));
  std::vector<std::vector<Param>> batches;
  const size_t batch = static_cast<size_t>(options_.insert_batch_rows);
  for (size_t begin = 0; begin < commit.evaluations.size(); begin += batch) {
    const size_t end = std::min(commit.evaluations.size(), begin + batch);
    SPRUNG_ASSIGN_OR_RETURN(std::vector<Param> params,
                            EncodeBatch(commit.study_id, commit.evaluations, begin, end));
    batches.push_back(std::move(params));
  }
  auto hook = [&](std::string_view step) {
    return options_.commit_hook ? options_.commit_hook(step) : absl::OkStatus();
  };

  return Run("CommitGeneration", [&](PgConnection& conn) -> absl::Status {
    pg::Transaction txn(conn);
    SPRUNG_RETURN_IF_ERROR(txn.Begin());
    SPRUNG_ASSIGN_OR_RETURN(pg::PgResult locked,
                            conn.Exec(pg::kLockStudy, {Param::Text(commit.study_id)}));
    if (locked.rows() == 0) {
      return absl::NotFoundError(absl::StrCat("no study \"", commit.study_id, "\""));
    }
    if (commit.lease.has_value()) SPRUNG_RETURN_IF_ERROR(CheckLeaseHeld(conn, *commit.lease));
    for (const std::vector<Param>& params : batches) {
      SPRUNG_RETURN_IF_ERROR(conn.Exec(pg::kInsertEvaluations, params).status());
    }
    SPRUNG_RETURN_IF_ERROR(hook("evaluations"));
    if (commit.front.has_value()) {
      SPRUNG_RETURN_IF_ERROR(
          conn.Exec(pg::kUpsertFront, {Param::Text(commit.study_id), Param::Int(commit.generation),
                                       Param::Text(pg::Int64ArrayLiteral(commit.front->eval_ids)),
                                       Param::Double(commit.front->hypervolume)})
              .status());
    }
    SPRUNG_RETURN_IF_ERROR(hook("front"));
    if (commit.checkpoint.has_value()) {
      SPRUNG_RETURN_IF_ERROR(conn.Exec(pg::kUpsertCheckpoint,
                                       {Param::Text(commit.study_id), Param::Int(commit.generation),
                                        Param::Bytes(commit.checkpoint->state)})
                                 .status());
    }
    SPRUNG_RETURN_IF_ERROR(conn.Exec(pg::kAdvanceGeneration,
                                     {Param::Text(commit.study_id), Param::Int(commit.generation)})
                               .status());
    if (commit.state.has_value()) {
      SPRUNG_RETURN_IF_ERROR(conn.Exec(pg::kUpdateStudyState,
                                       {Param::Text(commit.study_id),
                                        Param::Text(StudyStateName(commit.state->state)),
                                        Param::Text(commit.state->message),
                                        Param::Text(commit.lease.has_value() ? "true" : "false")})
                                 .status());
    }
    SPRUNG_RETURN_IF_ERROR(hook("checkpoint"));
    return txn.Commit();
  });
}

}  // namespace sprung::storage
