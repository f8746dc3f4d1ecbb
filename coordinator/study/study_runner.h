// StudyRunner: runs one study to the end on its own thread. The study's driver
// (study_driver.h: an algorithm's generations, or the identification loop) does the
// evaluations and commits them; the runner owns the thread, the stop requests and the final
// state: COMPLETED, CANCELLED or FAILED with the reason, stored and published. Abandon stops
// without a final state, so the study resumes from what is stored at the next start.
//
// Thread safety: Start, Cancel, Abandon and Join may be called from any thread; the plan,
// store, evaluator and hub are borrowed and must outlive the runner.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_

#include <atomic>
#include <thread>

#include "coordinator/study/study_run.h"

namespace sprung::coordinator {

class StudyRunner {
 public:
  StudyRunner(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
              ProgressHub* hub, RunnerOptions options = {});
  ~StudyRunner();  // cancels nothing; joins the thread if started

  void Start();
  // Asks the runner to stop; the study is marked cancelled when it stops.
  void Cancel() { run_.Cancel(); }
  // Stops the runner without changing the study's stored state (coordinator shutdown: the
  // study resumes from its checkpoint at the next start).
  void Abandon() { run_.Abandon(); }
  // Fences the run's commits (StudyRun::set_lease). Before Start only.
  void SetLease(storage::Lease lease) { run_.set_lease(std::move(lease)); }
  void Join();
  bool Finished() const { return finished_.load(); }

 private:
  void Run();

  StudyRun run_;
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_RUNNER_H_
