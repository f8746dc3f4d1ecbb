// StudyRun: what a running study keeps whatever its kind, and lends to the driver that does
// its evaluations (study_driver.h): the plan, the store and evaluator, the stop flags, the
// progress counters and the store writes, each retried while PostgreSQL is away.
//
// Thread safety: Cancel, Abandon and the flag getters may be called from any thread; the
// rest only from the runner's thread.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_RUN_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_RUN_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/study/progress.h"
#include "coordinator/study/study_plan.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct RunnerOptions {
  // Back-off while the store is unreachable: starts at initial, doubles up to max.
  std::chrono::milliseconds store_retry_initial{200};
  std::chrono::milliseconds store_retry_max{5000};
};

// What progress events report; the driver keeps it current.
struct RunCounters {
  int64_t done = 0;           // evaluations stored, this run and before
  int64_t failed = 0;
  int64_t done_at_start = 0;  // stored before this run (for the rate and ETA)
  std::optional<double> best;
  int front_size = 0;
  int generation = -1;        // the last committed generation
  double hypervolume = 0.0;
};

class StudyRun {
 public:
  // The plan, store, evaluator and hub are borrowed and must outlive the run.
  StudyRun(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
           ProgressHub* hub, RunnerOptions options);

  const StudyPlan& plan() const { return plan_; }
  storage::StudyStore& store() { return *store_; }
  Evaluator& evaluator() { return *evaluator_; }
  RunCounters& counters() { return counters_; }

  void Cancel();
  void Abandon();
  bool Cancelled() const { return cancelled_.load(); }
  bool Abandoned() const { return abandoned_.load(); }
  bool Stopping() const { return stop_.load(); }
  // Set once Cancel or Abandon was called, for evaluators to poll.
  const std::atomic<bool>* stop_flag() const { return &stop_; }

  // Starts the clock of the evaluation rate.
  void MarkStarted() { started_ = std::chrono::steady_clock::now(); }
  // Fences every commit with `lease` (docs/storage.md, "Leases"): once another replica took
  // the study over, the commit is refused and the run abandons itself, writing nothing more.
  // Call before the run starts.
  void set_lease(storage::Lease lease) { lease_ = std::move(lease); }
  const std::optional<storage::Lease>& lease() const { return lease_; }
  // Ends the lease, if any (best effort: the keeper releases it again when this fails).
  void ReleaseLease();

  // Each retried while the store is unavailable, until the run is abandoned.
  absl::Status SetState(storage::StudyState state, const std::string& message);
  absl::Status Store(const std::function<absl::Status()>& write);
  // Retried as well while the study is cancelled (a cancelled study still stores its state).
  // Also stores RUNNING when the last state change could not be stored; publishes WAITING
  // while the database is away; CANCELLED when cancelled meanwhile.
  absl::Status Commit(storage::GenerationCommit commit);
  // Retries `finish` (a study's closing analyses) while the store is unavailable; OK as soon
  // as the run is stopping.
  absl::Status Finish(const std::function<absl::Status()>& finish);

  void Publish(storage::StudyState state, const std::string& message);
  // For EvaluateControl::on_waiting: publishes and stores WAITING / RUNNING with the reason.
  void OnPoolWaiting(bool waiting, const std::string& why);
  // EvaluateControl with the run's stop flag and OnPoolWaiting.
  EvaluateControl Control(int batch_size);

 private:
  void SleepUnless(const std::atomic<bool>& flag, std::chrono::milliseconds d) const;
  // One state write, fenced by the lease when there is one (a lost lease abandons the run).
  absl::Status WriteState(storage::StudyState state, const std::string& message);
  // Abandons the run (logging why) when `write` was refused for a lost lease.
  void LetGoIfLeaseLost(const absl::Status& write);

  const StudyPlan& plan_;
  storage::StudyStore* store_;
  Evaluator* evaluator_;
  ProgressHub* hub_;
  RunnerOptions options_;
  RunCounters counters_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  // The last state change could not be stored (the database was away): the next commit
  // carries RUNNING, so no reader sees new rows beside a stale WAITING.
  bool state_stale_ = false;
  std::optional<storage::Lease> lease_;

  std::atomic<bool> cancelled_{false};
  std::atomic<bool> abandoned_{false};
  std::atomic<bool> stop_{false};  // cancelled_ || abandoned_
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_RUN_H_
