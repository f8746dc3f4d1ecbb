#include "coordinator/service/study_convert.h"

namespace sprung::coordinator {

using storage::StudyState;

v1::StudyState ToProto(StudyState state) {
  switch (state) {
    case StudyState::kPending:
      return v1::PENDING;
    case StudyState::kRunning:
      return v1::RUNNING;
    case StudyState::kWaiting:
      return v1::WAITING;
    case StudyState::kCompleted:
      return v1::COMPLETED;
    case StudyState::kFailed:
      return v1::FAILED;
    case StudyState::kCancelled:
      return v1::CANCELLED;
  }
  return v1::STUDY_STATE_UNSPECIFIED;
}

v1::Study ToProto(const storage::StudyRecord& r) {
  v1::Study s;
  s.set_id(r.id);
  s.set_name(r.name);
  s.set_owner(r.owner);
  s.set_state(ToProto(r.state));
  s.set_message(r.message);
  s.mutable_spec()->ParseFromString(r.spec);
  s.set_created_at_ms(r.created_at_ms);
  s.set_started_at_ms(r.started_at_ms);
  s.set_finished_at_ms(r.finished_at_ms);
  s.set_evaluations_done(r.evaluations_done);
  s.set_evaluations_failed(r.evaluations_failed);
  s.set_evaluations_total(r.evaluations_total);
  s.set_generation(r.generation);
  return s;
}

v1::ProgressEvent ToProto(const Progress& p) {
  v1::ProgressEvent e;
  e.set_study_id(p.study_id);
  e.set_state(ToProto(p.state));
  e.set_generation(p.generation);
  e.set_evaluations_done(p.evaluations_done);
  e.set_evaluations_total(p.evaluations_total);
  e.set_evaluations_failed(p.evaluations_failed);
  if (p.best_objective.has_value()) e.set_best_objective(*p.best_objective);
  e.set_front_size(p.front_size);
  e.set_hypervolume(p.hypervolume);
  e.set_evaluations_per_second(p.evaluations_per_second);
  e.set_eta_seconds(p.eta_seconds);
  e.set_message(p.message);
  e.set_time_ms(p.time_ms);
  return e;
}

v1::StoredEvaluation ToProto(const storage::EvaluationRecord& r) {
  v1::StoredEvaluation e;
  e.set_eval_id(r.eval_id);
  e.set_generation(r.generation);
  e.set_island(r.island);
  if (r.step.has_value()) e.set_step(*r.step);
  for (const auto& [k, v] : r.params) (*e.mutable_params())[k] = v;
  for (double v : r.objectives) e.add_objectives(v);
  for (double v : r.constraints) e.add_constraints(v);
  for (const auto& [k, v] : r.metrics) (*e.mutable_metrics())[k] = v;
  e.set_status(r.status);
  e.set_error(r.error);
  e.set_worker(r.worker);
  e.set_sim_ms(r.sim_ms);
  if (r.prediction.has_value()) {
    for (double v : r.prediction->mean) e.mutable_prediction()->add_mean(v);
    for (double v : r.prediction->sd) e.mutable_prediction()->add_sd(v);
  }
  return e;
}

Progress ProgressFromRecord(const storage::StudyRecord& r) {
  Progress p;
  p.study_id = r.id;
  p.state = r.state;
  p.generation = r.generation;
  p.evaluations_done = r.evaluations_done;
  p.evaluations_total = r.evaluations_total;
  p.evaluations_failed = r.evaluations_failed;
  p.message = r.message;
  p.time_ms = r.finished_at_ms != 0 ? r.finished_at_ms : r.started_at_ms;
  return p;
}

}  // namespace sprung::coordinator
