// StudyManager: the studies running in this coordinator. It owns each study's plan, progress
// hub and runner, launches new and resumed studies, cancels them, and on shutdown stops every
// runner without touching the stored state, so the next start resumes them. Thread-safe.
//
// With leases (LeaseOptions::holder set; docs/operations.md, "Several coordinators"), a study
// runs here only while this replica holds its lease: Launch takes it first, a keeper thread
// renews every held lease each ttl / 3, abandons a runner whose lease another replica took or
// whose study another replica marked ended (a cancel sent there), releases the leases of
// finished runners, abandons a runner that could not renew for a whole ttl (the database was
// away: its lease has run out, so another replica may take the study once the database
// returns), and then calls the adopter (the service's ResumeUnfinished), which
// launches the unfinished studies whose lease has run out, so the studies of a replica that
// died are resumed by another within about the lease time. Each round also announces the
// replica (StudyStore::AnnounceReplica), so that new and orphaned studies are placed on the
// least loaded live replica (ToLaunchHere); Shutdown withdraws it.
//
// Progress hubs are shared with watchers (a WatchStudy stream may outlive the runner), hence
// std::shared_ptr.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "coordinator/study/study_runner.h"

namespace sprung::coordinator {

struct LeaseOptions {
  std::string holder;  // this replica's id; empty: no leases (a single coordinator)
  // How long a lease lasts unrenewed: after a replica dies, its studies wait this long (plus
  // up to a third of it, the keeper's period) before another replica resumes them.
  std::chrono::milliseconds ttl{15000};
};

class StudyManager {
 public:
  // `store` and `evaluator` are borrowed and must outlive the manager.
  StudyManager(storage::StudyStore* store, Evaluator* evaluator, RunnerOptions options = {},
               LeaseOptions leases = {});
  ~StudyManager();  // Shutdown()

  // Starts running the stored study `plan->study_id` (from its checkpoint, if any).
  // ALREADY_EXISTS when it is running here already; with leases, FAILED_PRECONDITION when
  // another replica holds its lease (the store's error, naming it) or the study has ended.
  absl::Status Launch(std::unique_ptr<StudyPlan> plan, Progress initial);

  // NOT_FOUND when the study is not running here (finished or unknown).
  absl::Status Cancel(const std::string& study_id);

  // True while the study's runner runs here.
  bool Running(const std::string& study_id);

  // Of the unfinished studies `unfinished`, those this replica should launch now: not
  // running here and, with leases, neither held by another replica (a lease that has not
  // expired by this machine's clock, close enough for skipping; Launch decides by the
  // database's) nor placed on another live replica (placement.h: the least loaded). Without
  // leases every study not running here. When the store cannot be read, every study not
  // running here: Launch still refuses the held ones.
  std::set<std::string> ToLaunchHere(const std::vector<std::string>& unfinished);

  // The study's hub, or nullptr when it has not run in this process.
  std::shared_ptr<ProgressHub> Hub(const std::string& study_id);

  // With leases: called by the keeper after each round of renewals (not with leases off).
  // Set once, before studies are launched.
  void SetAdopter(std::function<void()> adopt);

  // Stops every runner (their studies stay resumable), waits for them and releases their
  // leases, so another replica may take them at once.
  void Shutdown();

 private:
  struct Entry {
    std::unique_ptr<StudyPlan> plan;
    std::shared_ptr<ProgressHub> hub;
    std::unique_ptr<StudyRunner> runner;
    std::optional<storage::Lease> lease;  // held by this replica, until released
    // When the lease was last taken or renewed, by this machine's steady clock: a runner
    // that could not renew for a whole ttl has lost its study to whoever takes it next.
    std::chrono::steady_clock::time_point renewed_at;
  };

  void KeepLeases();  // the keeper thread's loop
  void RenewOnce();
  void Announce();

  storage::StudyStore* store_;
  Evaluator* evaluator_;
  RunnerOptions options_;
  LeaseOptions leases_;
  std::function<void()> adopt_;
  absl::Mutex mu_;
  std::map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
  bool shut_down_ ABSL_GUARDED_BY(mu_) = false;
  std::thread keeper_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_MANAGER_H_
