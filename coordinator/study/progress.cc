#include "coordinator/study/progress.h"

#include <utility>
#include <vector>

namespace sprung::coordinator {

bool Progress::Terminal() const {
  return state == storage::StudyState::kCompleted || state == storage::StudyState::kFailed ||
         state == storage::StudyState::kCancelled;
}

ProgressHub::ProgressHub(Progress initial) : latest_(std::move(initial)) {}

void ProgressHub::Publish(Progress p) {
  absl::MutexLock calls(&calls_mu_);
  std::vector<Listener> to_call;
  {
    absl::MutexLock lock(&mu_);
    p.sequence = latest_.sequence + 1;
    latest_ = std::move(p);
    for (const auto& [token, listener] : listeners_) to_call.push_back(listener);
  }
  // Called outside mu_ so a listener may read Latest().
  for (const auto& listener : to_call) listener();
}

Progress ProgressHub::Latest() const {
  absl::MutexLock lock(&mu_);
  return latest_;
}

int ProgressHub::Subscribe(Listener listener) {
  absl::MutexLock lock(&mu_);
  const int token = next_token_++;
  listeners_[token] = std::move(listener);
  return token;
}

void ProgressHub::Unsubscribe(int token) {
  absl::MutexLock calls(&calls_mu_);
  absl::MutexLock lock(&mu_);
  listeners_.erase(token);
}

}  // namespace sprung::coordinator
