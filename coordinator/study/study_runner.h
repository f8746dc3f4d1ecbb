// StudyRunner: runs one study to the end on its own thread. Each generation it asks the
// algorithm for candidates, evaluates them through the Evaluator, tells the results back and
// commits, in one store transaction, the generation's evaluations, the front and the
// checkpoint; then it publishes progress. Started on a study with a checkpoint, it restores
// the algorithm and continues with the next generation, so a coordinator killed at any
// moment loses at most the generation in flight, which is re-evaluated identically.
//
// Thread safety: Start, Cancel and Join may be called from any thread; the plan, store,
// evaluator and hub are borrowed and must outlive the runner.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "coordinator/dispatch/evaluator.h"
#include "coordinator/study/checkpoint_envelope.h"
#include "coordinator/study/progress.h"
#include "coordinator/study/study_plan.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct RunnerOptions {
  // Back-off while the store is unreachable: starts at initial, doubles up to max.
  std::chrono::milliseconds store_retry_initial{200};
  std::chrono::milliseconds store_retry_max{5000};
};

class StudyRunner {
 public:
  StudyRunner(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
              ProgressHub* hub, RunnerOptions options = {});
  ~StudyRunner();  // cancels nothing; joins the thread if started

  void Start();
  // Asks the runner to stop; the study is marked cancelled when it stops.
  void Cancel();
  // Stops the runner without changing the study's stored state (coordinator shutdown: the
  // study resumes from its checkpoint at the next start).
  void Abandon();
  void Join();
  bool Finished() const { return finished_.load(); }

 private:
  void Run();
  absl::Status RunLoop();
  absl::Status EvaluateNominal();
  absl::Status CommitWithRetry(const storage::GenerationCommit& commit);
  // The evaluator's on_waiting: publishes and stores WAITING / RUNNING with the reason.
  void OnPoolWaiting(bool waiting, const std::string& why);
  // For the next commit: RUNNING if the last state change could not be stored.
  std::optional<storage::GenerationCommit::StateChange> StaleStateFix() const;
  // An identification study's loop instead of an algorithm's (identification_run.cc).
  absl::Status RunIdentification();
  // Retries `write` while the store is unavailable (until abandoned).
  absl::Status StoreWithRetry(const std::function<absl::Status()>& write);
  // The study type's analyses (study_finish.h), retried while the store is unavailable.
  absl::Status FinishWithRetry();
  absl::Status SetState(storage::StudyState state, const std::string& message);
  void PublishProgress(storage::StudyState state, const std::string& message);
  bool Stopping() const { return stop_.load(); }
  void SleepUnlessStopping(std::chrono::milliseconds d);
  double RawObjective(size_t i, double algorithm_value) const;

  const StudyPlan& plan_;
  storage::StudyStore* store_;
  Evaluator* evaluator_;
  ProgressHub* hub_;
  RunnerOptions options_;

  std::unique_ptr<Algorithm> algorithm_;
  CheckpointEnvelope envelope_;
  int64_t done_ = 0;
  int64_t failed_ = 0;
  int64_t done_at_start_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::optional<double> best_;
  int front_size_ = 0;
  int generation_ = -1;  // the last committed batch, when there is no algorithm
  double hypervolume_ = 0.0;
  // The last state change could not be stored (the database was away); see RunLoop.
  bool state_stale_ = false;

  std::atomic<bool> cancelled_{false};
  std::atomic<bool> abandoned_{false};
  std::atomic<bool> stop_{false};  // cancelled_ || abandoned_, for the evaluator to poll
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_
