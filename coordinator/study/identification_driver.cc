#include "coordinator/study/identification_driver.h"

#include <optional>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/io/resume_json.h"
#include "coordinator/study/fenced_writes.h"

namespace sprung::coordinator {
namespace {

namespace id = identification;
constexpr char kStepAnalysis[] = "identification_step";
constexpr char kResultAnalysis[] = "identification";
constexpr char kResumeAnalysis[] = "identification_resume";

// Sends the engine's jobs under the study's id, so the evaluator shares its workers fairly
// between this and the other running studies.
class StudyJobs : public Evaluator {
 public:
  StudyJobs(Evaluator* inner, std::string study_id)
      : inner_(inner), study_id_(std::move(study_id)) {}
  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& candidates,
                                                const EvaluateControl& control) override {
    return inner_->Evaluate(EvaluationJob{study_id_, job.input}, candidates, control);
  }

 private:
  Evaluator* inner_;
  std::string study_id_;
};

// The best fit stored so far (the latest front's point): its fit error and eval id.
absl::StatusOr<std::optional<std::pair<double, int64_t>>> StoredBest(storage::StudyStore& store,
                                                                     const std::string& id) {
  SPRUNG_ASSIGN_OR_RETURN(std::optional<storage::FrontRecord> front,
                          store.GetFront(id, std::nullopt));
  if (!front || front->eval_ids.empty()) return std::nullopt;
  storage::EvaluationFilter filter;
  filter.after_eval_id = front->eval_ids[0] - 1;
  filter.limit = 1;
  SPRUNG_ASSIGN_OR_RETURN(std::vector<storage::EvaluationRecord> rows,
                          store.ListEvaluations(id, filter));
  if (rows.empty() || rows[0].objectives.empty()) return std::nullopt;
  return std::make_pair(rows[0].objectives[0], rows[0].eval_id);
}

}  // namespace

absl::Status IdentificationDriver::Run(StudyRun& run) {
  const StudyPlan& plan = run.plan();
  storage::StudyStore& store = run.store();
  RunCounters& counters = run.counters();
  const id::IdentificationProblem& problem = *plan.identification()->problem;
  SPRUNG_ASSIGN_OR_RETURN(storage::StudyRecord study, store.GetStudy(plan.study_id));
  counters.done = counters.done_at_start = study.evaluations_done;
  counters.failed = study.evaluations_failed;
  // What a run before a coordinator restart already saved.
  SPRUNG_ASSIGN_OR_RETURN(auto analyses, store.ListAnalyses(plan.study_id));
  int steps_saved = 0;
  const std::string* resume_json = nullptr;  // the latest resume point
  for (const auto& [kind, json] : analyses) {
    if (kind == kResultAnalysis) return absl::OkStatus();
    if (kind == kStepAnalysis) ++steps_saved;
    if (kind == kResumeAnalysis) resume_json = &json;
  }
  std::optional<id::ResumePoint> resume;
  std::string running = "running";
  if (resume_json != nullptr) {
    absl::StatusOr<id::ResumePoint> point =
        id::ResumeFromJson(nlohmann::json::parse(*resume_json, nullptr, false));
    if (point.ok()) {
      resume = std::move(*point);
    } else {
      // Nothing is lost by starting again; the state message says why it did.
      running = absl::StrCat("running (the resume point is unreadable, started again: ",
                             point.status().message(), ")");
    }
  }
  SPRUNG_RETURN_IF_ERROR(run.SetState(storage::StudyState::kRunning, running));
  run.Publish(storage::StudyState::kRunning, running);

  int64_t next_id = 0;
  int batch = 0;
  int steps_done = 0;
  std::optional<std::pair<double, int64_t>> best;  // fit error, eval id
  if (resume) {
    // New evaluations follow the stored ones, and the front keeps the best stored fit.
    next_id = counters.done_at_start;
    batch = study.generation + 1;
    steps_done = static_cast<int>(resume->steps.size());
    SPRUNG_ASSIGN_OR_RETURN(best, StoredBest(store, plan.study_id));
  }
  absl::Status step_status;  // a step analysis or resume point the store refused
  id::RunControl control;
  control.resume_from = resume ? &*resume : nullptr;
  control.cancelled = run.stop_flag();
  control.on_waiting = [&run](bool waiting, const std::string& why) {
    run.OnPoolWaiting(waiting, why);
  };
  control.on_evaluated = [&](const id::EvaluatedBatch& b) -> absl::Status {
    SPRUNG_RETURN_IF_ERROR(step_status);
    storage::GenerationCommit commit;
    commit.study_id = plan.study_id;
    commit.generation = batch;
    int64_t batch_done = 0, batch_failed = 0;
    for (std::size_t i = 0; i < b.points->size(); ++i) {
      const id::PointResponse& r = (*b.responses)[i];
      storage::EvaluationRecord rec;
      rec.eval_id = next_id + static_cast<int64_t>(i);
      rec.generation = batch;
      rec.step = b.step;  // island stays 0: an identification has none
      for (std::size_t j = 0; j < b.parameters->size(); ++j) {
        rec.params[(*b.parameters)[j].name] = (*b.points)[i][static_cast<int>(j)];
      }
      rec.worker = r.worker;
      rec.sim_ms = r.sim_seconds * 1000.0;
      if (r.ok) {
        rec.status = "ok";
        rec.objectives = {r.fit_error};
        rec.metrics = {{"fit_error", r.fit_error}, {"validation_error", r.validation_error}};
        if (!best || r.fit_error < best->first) best = {r.fit_error, rec.eval_id};
      } else {
        rec.status = "failed";
        rec.error = r.message;
      }
      // A re-run after a restart repeats the stored evaluations: count only new ones.
      if (rec.eval_id >= counters.done_at_start) {
        ++batch_done;
        if (!r.ok) ++batch_failed;
      }
      commit.evaluations.push_back(std::move(rec));
    }
    if (best) commit.front = storage::FrontRecord{batch, {best->second}, 0.0};
    // No checkpoint: a restart resumes from the "identification_resume" analysis.
    SPRUNG_RETURN_IF_ERROR(run.Commit(std::move(commit)));
    next_id += static_cast<int64_t>(b.points->size());
    counters.done += batch_done;
    counters.failed += batch_failed;
    if (best) counters.best = best->first;
    counters.front_size = best ? 1 : 0;
    counters.generation = batch++;
    run.Publish(storage::StudyState::kRunning, absl::StrCat("step ", b.step, ": ", b.phase));
    return absl::OkStatus();
  };
  control.on_resume_point = [&](const id::ResumePoint& point) {
    if (!step_status.ok()) return;
    const std::string json = id::ResumeToJson(point).dump();
    step_status =
        run.Store([&] { return SaveRunAnalysis(store, plan.study_id, run.lease(), kResumeAnalysis, json); });
  };
  control.on_step = [&](const id::Step& step) {
    if (++steps_done <= steps_saved || !step_status.ok()) return;
    const std::string json = id::StepToJson(step, /*with_series=*/false).dump();
    step_status =
        run.Store([&] { return SaveRunAnalysis(store, plan.study_id, run.lease(), kStepAnalysis, json); });
  };

  StudyJobs evaluator(&run.evaluator(), plan.study_id);
  absl::StatusOr<id::IdentificationResult> result = id::Identify(problem, evaluator, control);
  if (run.Stopping()) return absl::OkStatus();
  if (!result.ok()) return result.status();
  SPRUNG_RETURN_IF_ERROR(step_status);
  const std::string json = id::ResultToJson(*result, /*with_series=*/true).dump();
  return run.Store([&] { return SaveRunAnalysis(store, plan.study_id, run.lease(), kResultAnalysis, json); });
}

}  // namespace sprung::coordinator
