#include "coordinator/study/study_run.h"

#include <algorithm>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "coordinator/study/store_retry.h"
#include "spdlog/spdlog.h"
#include "storage/validation.h"

namespace sprung::coordinator {
namespace {

using storage::StudyState;

int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

StudyRun::StudyRun(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
                   ProgressHub* hub, RunnerOptions options)
    : plan_(plan), store_(store), evaluator_(evaluator), hub_(hub), options_(options) {}

void StudyRun::Cancel() {
  cancelled_ = true;
  stop_ = true;
}

void StudyRun::Abandon() {
  abandoned_ = true;
  stop_ = true;
}

void StudyRun::ReleaseLease() {
  if (lease_.has_value()) (void)store_->ReleaseLease(*lease_);
}

void StudyRun::LetGoIfLeaseLost(const absl::Status& write) {
  if (!storage::IsLeaseLost(write)) return;
  // Another replica runs the study now: stop here and leave its state to that replica.
  spdlog::warn("event=lease_lost study={} reason=\"{}\"", plan_.study_id,
               std::string(write.message()));
  Abandon();
}

void StudyRun::SleepUnless(const std::atomic<bool>& flag, std::chrono::milliseconds d) const {
  const auto until = std::chrono::steady_clock::now() + d;
  while (!flag.load() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

absl::Status StudyRun::WriteState(StudyState state, const std::string& message) {
  if (!lease_.has_value()) return store_->UpdateStudyState(plan_.study_id, state, message);
  absl::Status s = store_->UpdateLeasedStudyState(*lease_, state, message);
  LetGoIfLeaseLost(s);
  return s;
}

absl::Status StudyRun::SetState(StudyState state, const std::string& message) {
  return Store([&] { return WriteState(state, message); });
}

absl::Status StudyRun::Store(const std::function<absl::Status()>& write) {
  RetryRules rules;
  rules.initial = options_.store_retry_initial;
  rules.max = options_.store_retry_max;
  // Not cut short by a cancel: the cancelled study's state must still be stored.
  rules.sleep = [this](std::chrono::milliseconds d) { SleepUnless(abandoned_, d); };
  rules.give_up = [this](const absl::Status& failure) -> std::optional<absl::Status> {
    if (abandoned_.load()) return failure;
    return std::nullopt;
  };
  absl::Status s = RetryWhileUnavailable(write, rules);
  LetGoIfLeaseLost(s);
  return s;
}

absl::Status StudyRun::Commit(storage::GenerationCommit commit) {
  // A batch was evaluated, so the study is running, whatever the store last managed to
  // record. Written with the batch, so no reader sees the new rows beside the old state.
  if (state_stale_) commit.state = storage::GenerationCommit::StateChange{StudyState::kRunning,
                                                                         "running"};
  RetryRules rules;
  rules.initial = options_.store_retry_initial;
  rules.max = options_.store_retry_max;
  rules.retry_aborted = true;
  rules.sleep = [this](std::chrono::milliseconds d) { SleepUnless(stop_, d); };
  rules.give_up = [this](const absl::Status& failure) -> std::optional<absl::Status> {
    if (abandoned_.load()) return failure;
    if (cancelled_.load()) return absl::CancelledError("cancelled while the database was away");
    return std::nullopt;
  };
  rules.on_first_failure = [this](const absl::Status& failure) {
    Publish(StudyState::kWaiting, absl::StrCat("database unavailable: ", failure.message()));
  };
  rules.on_recovered = [this] { Publish(StudyState::kRunning, "database reachable again"); };
  commit.lease = lease_;
  absl::Status s = RetryWhileUnavailable([&] { return store_->CommitGeneration(commit); }, rules);
  if (s.ok() && commit.state.has_value()) state_stale_ = false;
  LetGoIfLeaseLost(s);
  return s;
}

absl::Status StudyRun::Finish(const std::function<absl::Status()>& finish) {
  RetryRules rules;
  rules.initial = options_.store_retry_initial;
  rules.max = options_.store_retry_max;
  rules.sleep = [this](std::chrono::milliseconds d) { SleepUnless(stop_, d); };
  // The database went away between reading the results and storing the analysis.
  absl::Status s = RetryWhileUnavailable(
      [&] {
        absl::Status done = finish();
        return Stopping() ? absl::OkStatus() : done;
      },
      rules);
  LetGoIfLeaseLost(s);
  return s;
}

void StudyRun::Publish(StudyState state, const std::string& message) {
  Progress p;
  p.study_id = plan_.study_id;
  p.state = state;
  p.generation = counters_.generation;
  p.evaluations_done = counters_.done;
  p.evaluations_total = plan_.evaluations_total;
  p.evaluations_failed = counters_.failed;
  p.best_objective = counters_.best;
  p.front_size = counters_.front_size;
  p.hypervolume = counters_.hypervolume;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (elapsed > 0 && counters_.done > counters_.done_at_start) {
    p.evaluations_per_second =
        static_cast<double>(counters_.done - counters_.done_at_start) / elapsed;
    const int64_t left = std::max<int64_t>(0, plan_.evaluations_total - counters_.done);
    p.eta_seconds = static_cast<double>(left) / p.evaluations_per_second;
  }
  p.message = message;
  p.time_ms = NowMs();
  hub_->Publish(std::move(p));
}

void StudyRun::OnPoolWaiting(bool waiting, const std::string& why) {
  const StudyState state = waiting ? StudyState::kWaiting : StudyState::kRunning;
  Publish(state, why);
  // The stored state follows, so `sprung show` tells why the study is not moving.
  // PostgreSQL may be away as well (the store then gives up after its own retries): the
  // stored state is stale until the next commit carries it. Without that, a study whose
  // workers returned during a database outage went on running while GetStudy kept saying
  // WAITING until it finished.
  state_stale_ = !WriteState(state, why).ok();
}

EvaluateControl StudyRun::Control(int batch_size) {
  EvaluateControl control;
  control.batch_size = batch_size;
  control.cancelled = &stop_;
  control.on_waiting = [this](bool waiting, const std::string& why) {
    OnPoolWaiting(waiting, why);
  };
  return control;
}

}  // namespace sprung::coordinator
