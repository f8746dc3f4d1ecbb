#include "coordinator/study/study_manager.h"

#include <utility>
#include <vector>

namespace sprung::coordinator {

StudyManager::StudyManager(storage::StudyStore* store, Evaluator* evaluator,
                           RunnerOptions options)
    : store_(store), evaluator_(evaluator), options_(options) {}

StudyManager::~StudyManager() { Shutdown(); }

absl::Status StudyManager::Launch(std::unique_ptr<StudyPlan> plan, Progress initial) {
  absl::MutexLock lock(&mu_);
  if (shut_down_) return absl::UnavailableError("coordinator is shutting down");
  const std::string id = plan->study_id;
  auto it = entries_.find(id);
  if (it != entries_.end()) {
    if (!it->second.runner->Finished()) {
      return absl::AlreadyExistsError("study " + id + " is already running");
    }
    it->second.runner->Join();
    entries_.erase(it);
  }
  Entry e;
  e.plan = std::move(plan);
  e.hub = std::make_shared<ProgressHub>(std::move(initial));
  e.runner = std::make_unique<StudyRunner>(*e.plan, store_, evaluator_, e.hub.get(), options_);
  e.runner->Start();
  entries_.emplace(id, std::move(e));
  return absl::OkStatus();
}

absl::Status StudyManager::Cancel(const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(study_id);
  if (it == entries_.end() || it->second.runner->Finished()) {
    return absl::NotFoundError("study " + study_id + " is not running");
  }
  it->second.runner->Cancel();
  return absl::OkStatus();
}

std::shared_ptr<ProgressHub> StudyManager::Hub(const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(study_id);
  return it == entries_.end() ? nullptr : it->second.hub;
}

void StudyManager::Shutdown() {
  std::map<std::string, Entry> entries;
  {
    absl::MutexLock lock(&mu_);
    shut_down_ = true;
    entries.swap(entries_);
  }
  for (auto& [id, e] : entries) e.runner->Abandon();
  for (auto& [id, e] : entries) e.runner->Join();
}

}  // namespace sprung::coordinator
