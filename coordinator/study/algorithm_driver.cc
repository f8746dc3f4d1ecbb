#include "coordinator/study/algorithm_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/study/scoring.h"
#include "coordinator/study/study_finish.h"
#include "coordinator/study/warm_start.h"

namespace sprung::coordinator {
namespace {

using storage::StudyState;

const char* StatusText(sim::EvaluationStatus s) {
  switch (s) {
    case sim::EvaluationStatus::kOk:
      return "ok";
    case sim::EvaluationStatus::kInvalid:
      return "invalid";
    case sim::EvaluationStatus::kFailed:
      return "failed";
  }
  return "failed";
}

// Reference point from the first generation: worst value of each objective plus 10 % of the
// objective's range (or 1 when the range is zero), so every front point contributes.
std::vector<double> DeriveReference(const std::vector<PointResult>& results, int m) {
  std::vector<double> lo(m, std::numeric_limits<double>::infinity());
  std::vector<double> hi(m, -std::numeric_limits<double>::infinity());
  bool any = false;
  for (const auto& r : results) {
    if (!r.ok) continue;
    any = true;
    for (int j = 0; j < m; ++j) {
      lo[j] = std::min(lo[j], r.objectives[j]);
      hi[j] = std::max(hi[j], r.objectives[j]);
    }
  }
  if (!any) return {};
  std::vector<double> ref(m);
  for (int j = 0; j < m; ++j) {
    const double range = hi[j] - lo[j];
    ref[j] = hi[j] + (range > 0 ? 0.1 * range : 1.0);
  }
  return ref;
}

// One candidate's evaluation as the algorithm sees it (scoring.h) and as the store keeps it.
PointResult Score(const StudyPlan& plan, const ObjectiveScaling& scaling,
                  const sim::CandidateResult& r, storage::EvaluationRecord& rec) {
  rec.metrics = r.metrics;
  rec.sim_ms = r.sim_seconds * 1000.0;
  rec.status = StatusText(r.status);
  rec.error = r.message;
  if (r.status != sim::EvaluationStatus::kOk) {
    PointResult failed;
    failed.ok = false;
    return failed;
  }
  Scored scored = ScoreMetrics(plan, scaling, r.metrics);
  if (!scored.result.ok) {
    rec.status = "failed";
    rec.error = scored.error;
  }
  rec.objectives = std::move(scored.objectives);
  rec.constraints = std::move(scored.constraints);
  return scored.result;
}

// A model's forecast in the stored (raw) units; unset when there is none, or it does not give
// one finite value per objective (a forecast is a view, never a reason to lose a generation).
std::optional<storage::PredictionRecord> PredictionToRaw(const ObjectiveScaling& scaling,
                                                         const std::optional<Prediction>& p,
                                                         int num_objectives) {
  if (!p.has_value() || static_cast<int>(p->mean.size()) != num_objectives ||
      p->sd.size() != p->mean.size()) {
    return std::nullopt;
  }
  storage::PredictionRecord raw;
  for (size_t j = 0; j < p->mean.size(); ++j) {
    raw.mean.push_back(scaling.ToRaw(j, p->mean[j]));
    raw.sd.push_back(scaling.SpreadToRaw(j, p->sd[j]));
    if (!std::isfinite(raw.mean[j]) || !std::isfinite(raw.sd[j]) || raw.sd[j] < 0.0) {
      return std::nullopt;
    }
  }
  return raw;
}

}  // namespace

absl::Status AlgorithmDriver::Resume(StudyRun& run) {
  const StudyPlan& plan = run.plan();
  SPRUNG_ASSIGN_OR_RETURN(algorithm_, plan.make_algorithm());
  run.counters().generation = algorithm_->Generation() - 1;
  SPRUNG_ASSIGN_OR_RETURN(storage::StudyRecord study, run.store().GetStudy(plan.study_id));
  run.counters().done = run.counters().done_at_start = study.evaluations_done;
  run.counters().failed = study.evaluations_failed;

  SPRUNG_ASSIGN_OR_RETURN(auto checkpoint, run.store().LatestCheckpoint(plan.study_id));
  if (checkpoint.has_value()) {
    SPRUNG_ASSIGN_OR_RETURN(envelope_, DecodeCheckpoint(checkpoint->state));
    SPRUNG_RETURN_IF_ERROR(algorithm_->Restore(envelope_.algorithm_state));
    restored_ = true;
    run.counters().generation = algorithm_->Generation() - 1;
  }
  if (envelope_.reference_point.empty()) envelope_.reference_point = plan.reference_point;
  return absl::OkStatus();
}

absl::Status AlgorithmDriver::EvaluateNominal(StudyRun& run) {
  // Kaldas et al.'s normalisation (objective_scaling.h): the nominal design is the model as
  // given.
  const StudyPlan& plan = run.plan();
  sim::Candidate nominal{"nominal", {}};
  EvaluateControl control;
  control.batch_size = 1;
  control.cancelled = run.stop_flag();
  EvaluationJob job{plan.study_id, plan.input};
  SPRUNG_ASSIGN_OR_RETURN(auto out, run.evaluator().Evaluate(job, {nominal}, control));
  const sim::CandidateResult& r = out[0].result;
  if (r.status != sim::EvaluationStatus::kOk) {
    return absl::FailedPreconditionError(
        absl::StrCat("the nominal design could not be evaluated: ", r.message));
  }
  envelope_.nominal.assign(plan.objectives.size(), 1.0);
  for (size_t i = 0; i < plan.objectives.size(); ++i) {
    if (!plan.objectives[i].normalize_by_nominal) continue;
    auto it = r.metrics.find(plan.objectives[i].name);
    if (it == r.metrics.end() || !std::isfinite(it->second) || it->second == 0.0) {
      return absl::FailedPreconditionError(absl::StrCat(
          "objectives[", i, "] (", plan.objectives[i].name,
          "): the nominal value is zero or missing, so it cannot normalise"));
    }
    envelope_.nominal[i] = it->second;
  }
  return absl::OkStatus();
}

absl::Status AlgorithmDriver::Run(StudyRun& run) {
  const StudyPlan& plan = run.plan();
  SPRUNG_RETURN_IF_ERROR(Resume(run));
  SPRUNG_RETURN_IF_ERROR(run.SetState(StudyState::kRunning, "running"));
  run.Publish(StudyState::kRunning, "running");

  const bool needs_nominal =
      std::any_of(plan.objectives.begin(), plan.objectives.end(),
                  [](const ObjectiveDef& o) { return o.normalize_by_nominal; });
  if (needs_nominal && envelope_.nominal.empty()) SPRUNG_RETURN_IF_ERROR(EvaluateNominal(run));
  scaling_ = ObjectiveScaling(plan.objectives, envelope_.nominal);
  // A restored algorithm holds its prior points in its checkpoint already.
  if (!restored_ && plan.search() != nullptr && !plan.search()->warm_start.empty()) {
    PriorPoints prior;
    absl::Status read = run.Store([&]() -> absl::Status {
      SPRUNG_ASSIGN_OR_RETURN(prior, LoadWarmStart(run.store(), plan, plan.search()->warm_start,
                                                   scaling_));
      return absl::OkStatus();
    });
    if (!read.ok()) {
      return absl::Status(read.code(),
                          absl::StrCat("algorithm.bayesian.warm_start: ", read.message()));
    }
    SPRUNG_RETURN_IF_ERROR(algorithm_->Seed(prior));
    for (const auto& [x, result] : prior) prior_results_.push_back(result);
  }

  const EvaluateControl control = run.Control(plan.batch_size);
  std::optional<InFlight> next = Launch(run, control, run.counters().done);
  while (next.has_value()) {
    InFlight current = std::move(*next);
    next.reset();
    absl::StatusOr<std::vector<Outcome>> outcomes = Await(run, current);
    if (!outcomes.ok()) {
      if (run.Stopping()) break;
      return outcomes.status();
    }
    SPRUNG_ASSIGN_OR_RETURN(Told told, Tell(run, current, std::move(*outcomes)));
    // The next generation is on the workers while this one commits.
    next = Launch(run, control, run.counters().done + told.evaluations);
    absl::Status s = Commit(run, std::move(told));
    if (!s.ok()) {
      if (next.has_value()) {  // its results would be thrown away
        next->abort->store(true);
        (void)Await(run, *next);
      }
      if (run.Stopping()) break;
      return s;
    }
  }
  if (run.Stopping() || !NeedsFinishing(plan)) return absl::OkStatus();

  FinishContext context;
  context.plan = &plan;
  context.store = &run.store();
  context.lease = run.lease();
  context.evaluator = &run.evaluator();
  context.cancelled = run.stop_flag();
  context.scaling = scaling_;
  context.progress = [&run](const std::string& what) {
    run.Publish(StudyState::kRunning, what);
  };
  return run.Finish([&] { return FinishStudy(context); });
}

std::optional<AlgorithmDriver::InFlight> AlgorithmDriver::Launch(StudyRun& run,
                                                                 const EvaluateControl& control,
                                                                 int64_t committed) {
  const StudyPlan& plan = run.plan();
  if (algorithm_->Done() || run.Stopping()) return std::nullopt;
  InFlight g;
  g.points = algorithm_->Ask();
  if (plan.max_evaluations > 0 &&
      committed + static_cast<int64_t>(g.points.size()) > plan.max_evaluations) {
    return std::nullopt;  // only whole generations run; the budget is reached
  }
  auto candidates = std::make_shared<std::vector<sim::Candidate>>(g.points.size());
  for (size_t i = 0; i < g.points.size(); ++i) {
    (*candidates)[i].id = std::to_string(g.points[i].id);
    for (size_t v = 0; v < plan.problem.variables.size(); ++v) {
      (*candidates)[i].parameters[plan.problem.variables[v].name] = g.points[i].x[v];
    }
  }
  g.candidates = candidates;
  g.reports = std::make_shared<PoolReports>();
  g.abort = std::make_shared<std::atomic<bool>>(false);
  EvaluateControl threaded = control;
  threaded.cancelled = g.abort.get();
  threaded.on_waiting = [reports = g.reports](bool waiting, const std::string& why) {
    absl::MutexLock lock(&reports->mu);
    reports->waiting.emplace_back(waiting, why);
  };
  Evaluator* evaluator = &run.evaluator();
  g.outcomes = std::async(std::launch::async,
                          [evaluator, job = EvaluationJob{plan.study_id, plan.input},
                           candidates = g.candidates, abort = g.abort, threaded] {
                            return evaluator->Evaluate(job, *candidates, threaded);
                          });
  return g;
}

absl::StatusOr<std::vector<Outcome>> AlgorithmDriver::Await(StudyRun& run, InFlight& generation) {
  auto pass_on = [&] {
    std::vector<std::pair<bool, std::string>> reports;
    {
      absl::MutexLock lock(&generation.reports->mu);
      reports.swap(generation.reports->waiting);
    }
    for (const auto& [waiting, why] : reports) run.OnPoolWaiting(waiting, why);
  };
  while (generation.outcomes.wait_for(std::chrono::milliseconds(50)) !=
         std::future_status::ready) {
    if (run.Stopping()) generation.abort->store(true);
    pass_on();
  }
  pass_on();
  return generation.outcomes.get();
}

absl::StatusOr<AlgorithmDriver::Told> AlgorithmDriver::Tell(StudyRun& run,
                                                           const InFlight& generation,
                                                           std::vector<Outcome> outcomes) {
  const StudyPlan& plan = run.plan();
  const int m = plan.problem.num_objectives;
  const std::vector<CandidatePoint>& points = generation.points;
  const std::vector<sim::Candidate>& candidates = *generation.candidates;
  std::vector<PointResult> results(points.size());
  Told told;
  told.evaluations = static_cast<int64_t>(points.size());
  storage::GenerationCommit& commit = told.commit;
  commit.study_id = plan.study_id;
  commit.generation = points.empty() ? algorithm_->Generation() : points[0].generation;
  commit.evaluations.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    storage::EvaluationRecord& rec = commit.evaluations[i];
    rec.eval_id = points[i].id;
    rec.generation = points[i].generation;
    rec.island = points[i].island;
    rec.params = candidates[i].parameters;
    rec.worker = outcomes[i].worker;
    results[i] = Score(plan, scaling_, outcomes[i].result, rec);
    results[i].id = points[i].id;
    rec.prediction = PredictionToRaw(scaling_, points[i].prediction, m);
    if (!results[i].ok) ++told.failed;
  }
  SPRUNG_RETURN_IF_ERROR(algorithm_->Tell(results));
  RunCounters& counters = run.counters();
  counters.generation = algorithm_->Generation() - 1;
  if (m >= 2 && envelope_.reference_point.empty()) {
    // A warm-started first generation may be one point: the prior spans the region too.
    std::vector<PointResult> spread = prior_results_;
    spread.insert(spread.end(), results.begin(), results.end());
    envelope_.reference_point = DeriveReference(spread, m);
  }

  std::vector<FrontMember> front = algorithm_->Front();
  storage::FrontRecord fr;
  fr.generation = commit.generation;
  std::vector<std::vector<double>> pts;
  for (const auto& f : front) {
    fr.eval_ids.push_back(f.id);
    pts.push_back(f.objectives);
  }
  counters.front_size = static_cast<int>(front.size());
  if (m >= 2 && !envelope_.reference_point.empty()) {
    auto hv = Hypervolume(pts, envelope_.reference_point);
    if (hv.ok()) counters.hypervolume = *hv;
  }
  if (front.size() == 1) {  // single-objective algorithms report their best point
    double best = 0;
    for (int j = 0; j < m; ++j) {
      best += plan.objectives[j].weight * scaling_.ToRaw(j, front[0].objectives[j]);
    }
    counters.best = best;
  }
  fr.hypervolume = counters.hypervolume;
  commit.front = fr;
  // Taken before the next generation is asked for: a resume asks for it again, identically.
  envelope_.algorithm_state = algorithm_->Checkpoint();
  commit.checkpoint = storage::CheckpointRecord{commit.generation, EncodeCheckpoint(envelope_)};
  return told;
}

absl::Status AlgorithmDriver::Commit(StudyRun& run, Told told) {
  const int generation = told.commit.generation;
  SPRUNG_RETURN_IF_ERROR(run.Commit(std::move(told.commit)));
  RunCounters& counters = run.counters();
  counters.done += told.evaluations;
  counters.failed += told.failed;
  run.Publish(StudyState::kRunning, absl::StrCat("generation ", generation));
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
