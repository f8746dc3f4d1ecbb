#include "storage/postgres/postgres_rows.h"

#include "common/status_macros.h"
#include "storage/postgres/pg_codec.h"

namespace sprung::storage::pg {

absl::StatusOr<StudyRecord> StudyFromRow(const PgResult& r, int row) {
  StudyRecord study;
  study.id = std::string(r.Text(row, 0));
  study.name = std::string(r.Text(row, 1));
  study.owner = std::string(r.Text(row, 2));
  study.spec = r.Bytes(row, 3);
  study.spec_json = std::string(r.Text(row, 4));
  SPRUNG_ASSIGN_OR_RETURN(study.state, ParseStudyState(std::string(r.Text(row, 5))));
  study.message = std::string(r.Text(row, 6));
  study.created_at_ms = r.Int(row, 7);
  study.started_at_ms = r.Int(row, 8);
  study.finished_at_ms = r.Int(row, 9);
  study.evaluations_done = r.Int(row, 10);
  study.evaluations_failed = r.Int(row, 11);
  study.evaluations_total = r.Int(row, 12);
  study.generation = static_cast<int>(r.Int(row, 13));
  return study;
}

absl::StatusOr<EvaluationRecord> EvaluationFromRow(const PgResult& r, int row) {
  EvaluationRecord e;
  e.eval_id = r.Int(row, 0);
  e.generation = static_cast<int>(r.Int(row, 1));
  e.island = static_cast<int>(r.Int(row, 2));
  SPRUNG_ASSIGN_OR_RETURN(e.params, DoubleMapFromJson(r.Text(row, 3)));
  SPRUNG_ASSIGN_OR_RETURN(e.objectives, ParseFloat8Array(r.Text(row, 4)));
  SPRUNG_ASSIGN_OR_RETURN(e.constraints, ParseFloat8Array(r.Text(row, 5)));
  SPRUNG_ASSIGN_OR_RETURN(e.metrics, DoubleMapFromJson(r.Text(row, 6)));
  e.status = std::string(r.Text(row, 7));
  e.error = std::string(r.Text(row, 8));
  e.worker = std::string(r.Text(row, 9));
  e.sim_ms = r.Double(row, 10);
  e.created_at_ms = r.Int(row, 11);
  if (!r.IsNull(row, 12)) e.step = static_cast<int>(r.Int(row, 12));
  if (!r.IsNull(row, 13)) {
    PredictionRecord p;
    SPRUNG_ASSIGN_OR_RETURN(p.mean, ParseFloat8Array(r.Text(row, 13)));
    SPRUNG_ASSIGN_OR_RETURN(p.sd, ParseFloat8Array(r.Text(row, 14)));
    e.prediction = std::move(p);
  }
  return e;
}

absl::StatusOr<FrontRecord> FrontFromRow(const PgResult& r, int row) {
  FrontRecord front;
  front.generation = static_cast<int>(r.Int(row, 0));
  SPRUNG_ASSIGN_OR_RETURN(front.eval_ids, ParseInt64Array(r.Text(row, 1)));
  front.hypervolume = r.Double(row, 2);
  return front;
}

Lease LeaseFromRow(const PgResult& r, int row) {
  return Lease{std::string(r.Text(row, 0)), std::string(r.Text(row, 1)), r.Int(row, 2),
               r.Int(row, 3)};
}

}  // namespace sprung::storage::pg
