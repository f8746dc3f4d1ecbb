// StudyManager: the studies running in this coordinator. It owns each study's plan, progress
// hub and runner, launches new and resumed studies, cancels them, and on shutdown stops every
// runner without touching the stored state, so the next start resumes them. Thread-safe.
//
// Progress hubs are shared with watchers (a WatchStudy stream may outlive the runner), hence
// std::shared_ptr.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_

#include <map>
#include <memory>
#include <string>

#include "absl/synchronization/mutex.h"
#include "coordinator/study/study_runner.h"

namespace sprung::coordinator {

class StudyManager {
 public:
  // `store` and `evaluator` are borrowed and must outlive the manager.
  StudyManager(storage::StudyStore* store, Evaluator* evaluator, RunnerOptions options = {});
  ~StudyManager();  // Shutdown()

  // Starts running the stored study `plan->study_id` (from its checkpoint, if any).
  // ALREADY_EXISTS when it is running here already.
  absl::Status Launch(std::unique_ptr<StudyPlan> plan, Progress initial);

  // NOT_FOUND when the study is not running here (finished or unknown).
  absl::Status Cancel(const std::string& study_id);

  // The study's hub, or nullptr when it has not run in this process.
  std::shared_ptr<ProgressHub> Hub(const std::string& study_id);

  // Stops every runner (their studies stay resumable) and waits for them.
  void Shutdown();

 private:
  struct Entry {
    std::unique_ptr<StudyPlan> plan;
    std::shared_ptr<ProgressHub> hub;
    std::unique_ptr<StudyRunner> runner;
  };

  storage::StudyStore* store_;
  Evaluator* evaluator_;
  RunnerOptions options_;
  absl::Mutex mu_;
  std::map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
  bool shut_down_ ABSL_GUARDED_BY(mu_) = false;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_
