// Progress of a running study and the hub that fans it out to watchers (WatchStudy streams,
// the dashboard). Thread-safe. The hub keeps only the latest event: a slow watcher skips
// intermediate events instead of holding the study back or growing a queue.
#ifndef SPRUNG_COORDINATOR_STUDY_PROGRESS_H_
#define SPRUNG_COORDINATOR_STUDY_PROGRESS_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "absl/synchronization/mutex.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct Progress {
  std::string study_id;
  storage::StudyState state = storage::StudyState::kPending;
  int generation = -1;
  int64_t evaluations_done = 0;
  int64_t evaluations_total = 0;
  int64_t evaluations_failed = 0;
  std::optional<double> best_objective;
  int front_size = 0;
  double hypervolume = 0.0;
  double evaluations_per_second = 0.0;
  double eta_seconds = 0.0;
  std::string message;
  int64_t time_ms = 0;
  int64_t sequence = 0;  // increases with every event published

  bool Terminal() const;
};

class ProgressHub {
 public:
  using Listener = std::function<void()>;

  explicit ProgressHub(Progress initial);

  // Stores `p` as the latest event (assigning its sequence) and calls every listener.
  // Listeners must not block: they read Latest() and schedule their own work.
  void Publish(Progress p);
  Progress Latest() const;

  // Returns a token for Unsubscribe. The listener runs on the publishing thread.
  int Subscribe(Listener listener);
  // After Unsubscribe returns the listener is not running and never runs again, so its
  // captures may be destroyed. REQUIRES: not called from inside a listener.
  void Unsubscribe(int token);

 private:
  absl::Mutex calls_mu_;  // held while listeners run; ordered before mu_
  mutable absl::Mutex mu_;
  Progress latest_ ABSL_GUARDED_BY(mu_);
  std::map<int, Listener> listeners_ ABSL_GUARDED_BY(mu_);
  int next_token_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_PROGRESS_H_
