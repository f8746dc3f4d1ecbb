#include "coordinator/study/study_runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "coordinator/algorithms/hypervolume.h"
#include "coordinator/study/study_finish.h"

namespace sprung::coordinator {
namespace {

using storage::StudyState;

int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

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

}  // namespace

StudyRunner::StudyRunner(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
                         ProgressHub* hub, RunnerOptions options)
    : plan_(plan), store_(store), evaluator_(evaluator), hub_(hub), options_(options) {}

StudyRunner::~StudyRunner() { Join(); }

void StudyRunner::Start() { thread_ = std::thread([this] { Run(); }); }

void StudyRunner::Cancel() {
  cancelled_ = true;
  stop_ = true;
}

void StudyRunner::Abandon() {
  abandoned_ = true;
  stop_ = true;
}

void StudyRunner::Join() {
  if (thread_.joinable()) thread_.join();
}

void StudyRunner::SleepUnlessStopping(std::chrono::milliseconds d) {
  const auto until = std::chrono::steady_clock::now() + d;
  while (!Stopping() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

absl::Status StudyRunner::SetState(StudyState state, const std::string& message) {
  return StoreWithRetry(
      [&] { return store_->UpdateStudyState(plan_.study_id, state, message); });
}

absl::Status StudyRunner::StoreWithRetry(const std::function<absl::Status()>& write) {
  auto delay = options_.store_retry_initial;
  for (;;) {
    absl::Status s = write();
    if (s.ok() || !absl::IsUnavailable(s)) return s;
    // The database is away; keep what we know and try again.
    if (abandoned_.load()) return s;
    SleepUnlessStopping(delay);
    delay = std::min(delay * 2, options_.store_retry_max);
  }
}

void StudyRunner::PublishProgress(StudyState state, const std::string& message) {
  Progress p;
  p.study_id = plan_.study_id;
  p.state = state;
  p.generation = algorithm_ ? algorithm_->Generation() - 1 : generation_;
  p.evaluations_done = done_;
  p.evaluations_total = plan_.evaluations_total;
  p.evaluations_failed = failed_;
  p.best_objective = best_;
  p.front_size = front_size_;
  p.hypervolume = hypervolume_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (elapsed > 0 && done_ > done_at_start_) {
    p.evaluations_per_second = static_cast<double>(done_ - done_at_start_) / elapsed;
    const int64_t left = std::max<int64_t>(0, plan_.evaluations_total - done_);
    p.eta_seconds = static_cast<double>(left) / p.evaluations_per_second;
  }
  p.message = message;
  p.time_ms = NowMs();
  hub_->Publish(std::move(p));
}

double StudyRunner::RawObjective(size_t i, double v) const {
  const ObjectiveDef& o = plan_.objectives[i];
  if (o.normalize_by_nominal && i < envelope_.nominal.size()) v *= std::fabs(envelope_.nominal[i]);
  return o.maximize ? -v : v;
}

void StudyRunner::Run() {
  started_ = std::chrono::steady_clock::now();
  absl::Status s = RunLoop();
  if (abandoned_.load()) {
    finished_ = true;
    return;
  }
  StudyState final_state = StudyState::kCompleted;
  std::string message = "completed";
  if (cancelled_.load()) {
    final_state = StudyState::kCancelled;
    message = "cancelled by request";
  } else if (!s.ok()) {
    final_state = StudyState::kFailed;
    message = std::string(s.message());
  }
  absl::Status st = SetState(final_state, message);
  if (!st.ok() && !abandoned_.load()) {
    message += absl::StrCat(" (state not stored: ", st.message(), ")");
  }
  PublishProgress(final_state, message);
  finished_ = true;
}

absl::Status StudyRunner::EvaluateNominal() {
  // seed 000's normalisation q_i = qbar_i / qn_i: the nominal design is the model as given.
  sim::Candidate nominal{"nominal", {}};
  EvaluateControl control;
  control.batch_size = 1;
  control.cancelled = &stop_;
  EvaluationJob job{plan_.study_id, plan_.input};
  auto out = evaluator_->Evaluate(job, {nominal}, control);
  if (!out.ok()) return out.status();
  const sim::CandidateResult& r = (*out)[0].result;
  if (r.status != sim::EvaluationStatus::kOk) {
    return absl::FailedPreconditionError(
        absl::StrCat("the nominal design could not be evaluated: ", r.message));
  }
  envelope_.nominal.assign(plan_.objectives.size(), 1.0);
  for (size_t i = 0; i < plan_.objectives.size(); ++i) {
    if (!plan_.objectives[i].normalize_by_nominal) continue;
    auto it = r.metrics.find(plan_.objectives[i].name);
    if (it == r.metrics.end() || !std::isfinite(it->second) || it->second == 0.0) {
      return absl::FailedPreconditionError(absl::StrCat(
          "objectives[", i, "] (", plan_.objectives[i].name,
          "): the nominal value is zero or missing, so it cannot normalise"));
    }
    envelope_.nominal[i] = it->second;
  }
  return absl::OkStatus();
}

void StudyRunner::OnPoolWaiting(bool waiting, const std::string& why) {
  PublishProgress(waiting ? StudyState::kWaiting : StudyState::kRunning, why);
  // The stored state follows, so `sprung show` tells why the study is not moving.
  // PostgreSQL may be away as well (the store then gives up after its own retries): the
  // stored state is stale until the next commit carries it (StaleStateFix). Without that,
  // a study whose workers returned during a database outage went on running while GetStudy
  // kept saying WAITING until it finished.
  state_stale_ = !store_
                      ->UpdateStudyState(plan_.study_id,
                                         waiting ? StudyState::kWaiting : StudyState::kRunning,
                                         why)
                      .ok();
}

std::optional<storage::GenerationCommit::StateChange> StudyRunner::StaleStateFix() const {
  // A batch was evaluated, so the study is running, whatever the store last managed to
  // record. Written with the batch, so no reader sees the new rows beside the old state.
  if (!state_stale_) return std::nullopt;
  return storage::GenerationCommit::StateChange{StudyState::kRunning, "running"};
}

absl::Status StudyRunner::CommitWithRetry(const storage::GenerationCommit& commit) {
  auto delay = options_.store_retry_initial;
  bool waiting = false;
  for (;;) {
    absl::Status s = store_->CommitGeneration(commit);
    if (s.ok()) {
      if (commit.state.has_value()) state_stale_ = false;
      if (waiting) PublishProgress(StudyState::kRunning, "database reachable again");
      return s;
    }
    if (!absl::IsUnavailable(s) && !absl::IsAborted(s)) return s;
    if (abandoned_.load()) return s;
    if (!waiting) {
      waiting = true;
      PublishProgress(StudyState::kWaiting, absl::StrCat("database unavailable: ", s.message()));
    }
    SleepUnlessStopping(delay);
    if (cancelled_.load()) return absl::CancelledError("cancelled while the database was away");
    delay = std::min(delay * 2, options_.store_retry_max);
  }
}

absl::Status StudyRunner::RunLoop() {
  if (plan_.identification) return RunIdentification();
  auto algorithm = plan_.make_algorithm();
  if (!algorithm.ok()) return algorithm.status();
  algorithm_ = std::move(*algorithm);

  auto study = store_->GetStudy(plan_.study_id);
  if (!study.ok()) return study.status();
  done_ = done_at_start_ = study->evaluations_done;
  failed_ = study->evaluations_failed;

  auto checkpoint = store_->LatestCheckpoint(plan_.study_id);
  if (!checkpoint.ok()) return checkpoint.status();
  if (checkpoint->has_value()) {
    auto env = DecodeCheckpoint((*checkpoint)->state);
    if (!env.ok()) return env.status();
    envelope_ = std::move(*env);
    absl::Status rs = algorithm_->Restore(envelope_.algorithm_state);
    if (!rs.ok()) return rs;
  }
  if (envelope_.reference_point.empty()) envelope_.reference_point = plan_.reference_point;
  {
    absl::Status st = SetState(StudyState::kRunning, "running");
    if (!st.ok()) return st;
  }
  PublishProgress(StudyState::kRunning, "running");

  const bool needs_nominal =
      std::any_of(plan_.objectives.begin(), plan_.objectives.end(),
                  [](const ObjectiveDef& o) { return o.normalize_by_nominal; });
  if (needs_nominal && envelope_.nominal.empty()) {
    absl::Status ns = EvaluateNominal();
    if (!ns.ok()) return ns;
  }

  const int m = plan_.problem.num_objectives;
  const int c = plan_.problem.num_constraints;
  EvaluateControl control;
  control.batch_size = plan_.batch_size;
  control.cancelled = &stop_;
  control.on_waiting = [this](bool waiting, const std::string& why) {
    OnPoolWaiting(waiting, why);
  };
  const EvaluationJob job{plan_.study_id, plan_.input};

  while (!algorithm_->Done() && !Stopping()) {
    std::vector<CandidatePoint> points = algorithm_->Ask();
    if (plan_.max_evaluations > 0 &&
        done_ + static_cast<int64_t>(points.size()) > plan_.max_evaluations) {
      break;  // only whole generations run; the budget is reached
    }
    std::vector<sim::Candidate> candidates(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      candidates[i].id = std::to_string(points[i].id);
      for (size_t v = 0; v < plan_.problem.variables.size(); ++v) {
        candidates[i].parameters[plan_.problem.variables[v].name] = points[i].x[v];
      }
    }
    auto outcomes = evaluator_->Evaluate(job, candidates, control);
    if (!outcomes.ok()) {
      if (absl::IsCancelled(outcomes.status()) && Stopping()) break;
      return outcomes.status();
    }

    std::vector<PointResult> results(points.size());
    int64_t generation_failed = 0;
    storage::GenerationCommit commit;
    commit.study_id = plan_.study_id;
    commit.generation = points.empty() ? algorithm_->Generation() : points[0].generation;
    commit.evaluations.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      const sim::CandidateResult& r = (*outcomes)[i].result;
      PointResult& pr = results[i];
      storage::EvaluationRecord& rec = commit.evaluations[i];
      pr.id = points[i].id;
      rec.eval_id = points[i].id;
      rec.generation = points[i].generation;
      rec.island = points[i].island;
      rec.params = candidates[i].parameters;
      rec.metrics = r.metrics;
      rec.worker = (*outcomes)[i].worker;
      rec.sim_ms = r.sim_seconds * 1000.0;
      rec.status = StatusText(r.status);
      rec.error = r.message;
      pr.ok = r.status == sim::EvaluationStatus::kOk;
      if (pr.ok) {
        for (int j = 0; j < m && pr.ok; ++j) {
          auto it = r.metrics.find(plan_.objectives[j].name);
          if (it == r.metrics.end() || !std::isfinite(it->second)) {
            pr.ok = false;
            rec.status = "failed";
            rec.error = absl::StrCat("objective ", plan_.objectives[j].name, " is not finite");
            break;
          }
          double v = plan_.objectives[j].maximize ? -it->second : it->second;
          if (plan_.objectives[j].normalize_by_nominal) v /= std::fabs(envelope_.nominal[j]);
          pr.objectives.push_back(v);
          rec.objectives.push_back(it->second);
        }
        for (int k = 0; k < c && pr.ok; ++k) {
          auto it = r.metrics.find(plan_.constraints[k].name);
          if (it == r.metrics.end() || !std::isfinite(it->second)) {
            pr.ok = false;
            rec.status = "failed";
            rec.error = absl::StrCat("constraint ", plan_.constraints[k].name, " is not finite");
            break;
          }
          const ConstraintDef& cd = plan_.constraints[k];
          pr.violations.push_back(cd.less_equal ? std::max(0.0, it->second - cd.bound)
                                                : std::max(0.0, cd.bound - it->second));
          rec.constraints.push_back(it->second);
        }
        if (!pr.ok) {
          pr.objectives.clear();
          pr.violations.clear();
          rec.objectives.clear();
          rec.constraints.clear();
        }
      }
      if (!pr.ok) ++generation_failed;
    }
    absl::Status ts = algorithm_->Tell(results);
    if (!ts.ok()) return ts;
    if (m >= 2 && envelope_.reference_point.empty()) {
      envelope_.reference_point = DeriveReference(results, m);
    }

    std::vector<FrontMember> front = algorithm_->Front();
    storage::FrontRecord fr;
    fr.generation = commit.generation;
    std::vector<std::vector<double>> pts;
    for (const auto& f : front) {
      fr.eval_ids.push_back(f.id);
      pts.push_back(f.objectives);
    }
    front_size_ = static_cast<int>(front.size());
    if (m >= 2 && !envelope_.reference_point.empty()) {
      auto hv = Hypervolume(pts, envelope_.reference_point);
      if (hv.ok()) hypervolume_ = *hv;
    }
    if (front.size() == 1) {  // single-objective algorithms report their best point
      double best = 0;
      for (int j = 0; j < m; ++j) best += plan_.objectives[j].weight * RawObjective(j, front[0].objectives[j]);
      best_ = best;
    }
    fr.hypervolume = hypervolume_;
    commit.front = fr;
    envelope_.algorithm_state = algorithm_->Checkpoint();
    commit.checkpoint.generation = commit.generation;
    commit.checkpoint.state = EncodeCheckpoint(envelope_);
    commit.state = StaleStateFix();

    absl::Status cs = CommitWithRetry(commit);
    if (!cs.ok()) {
      if (Stopping()) break;
      return cs;
    }
    done_ += static_cast<int64_t>(points.size());
    failed_ += generation_failed;
    PublishProgress(StudyState::kRunning, absl::StrCat("generation ", commit.generation));
  }
  if (Stopping() || !NeedsFinishing(plan_)) return absl::OkStatus();
  return FinishWithRetry();
}

absl::Status StudyRunner::FinishWithRetry() {
  FinishContext context;
  context.plan = &plan_;
  context.store = store_;
  context.evaluator = evaluator_;
  context.cancelled = &stop_;
  context.nominal = envelope_.nominal;
  context.nominal.resize(plan_.objectives.size(), 1.0);
  context.progress = [this](const std::string& what) {
    PublishProgress(StudyState::kRunning, what);
  };
  auto delay = options_.store_retry_initial;
  for (;;) {
    absl::Status s = FinishStudy(context);
    if (Stopping()) return absl::OkStatus();
    if (s.ok() || !absl::IsUnavailable(s)) return s;
    // The database went away between reading the results and storing the analysis.
    SleepUnlessStopping(delay);
    delay = std::min(delay * 2, options_.store_retry_max);
  }
}

}  // namespace sprung::coordinator
