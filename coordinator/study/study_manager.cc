#include "coordinator/study/study_manager.h"

#include <utility>
#include <vector>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "coordinator/study/placement.h"
#include "spdlog/spdlog.h"
#include "storage/validation.h"

namespace sprung::coordinator {

StudyManager::StudyManager(storage::StudyStore* store, Evaluator* evaluator,
                           RunnerOptions options, LeaseOptions leases)
    : store_(store), evaluator_(evaluator), options_(options), leases_(std::move(leases)) {
  if (leases_.holder.empty()) return;
  Announce();  // before the first placement, so that this replica counts in it
  keeper_ = std::thread([this] { KeepLeases(); });
}

StudyManager::~StudyManager() { Shutdown(); }

void StudyManager::SetAdopter(std::function<void()> adopt) {
  absl::MutexLock lock(&mu_);
  adopt_ = std::move(adopt);
}

absl::Status StudyManager::Launch(std::unique_ptr<StudyPlan> plan, Progress initial) {
  absl::MutexLock lock(&mu_);
  if (shut_down_) return absl::UnavailableError("coordinator is shutting down");
  const std::string id = plan->study_id;
  auto it = entries_.find(id);
  std::optional<storage::Lease> held;
  if (it != entries_.end()) {
    if (!it->second.runner->Finished()) {
      return absl::AlreadyExistsError("study " + id + " is already running");
    }
    it->second.runner->Join();
    held = it->second.lease;
    entries_.erase(it);
  }
  Entry e;
  if (!leases_.holder.empty()) {
    // Re-acquiring a lease this replica holds renews it at the same epoch.
    e.renewed_at = std::chrono::steady_clock::now();
    absl::StatusOr<storage::Lease> lease = store_->AcquireLease(id, leases_.holder, leases_.ttl);
    if (!lease.ok()) return lease.status();
    // Read under the lease: a study that ended (and let its lease go) between the caller's
    // list of unfinished studies and this acquisition must not run, or its closing analyses
    // would be stored twice.
    absl::StatusOr<storage::StudyRecord> stored = store_->GetStudy(id);
    if (!stored.ok() || storage::StudyEnded(stored->state)) {
      (void)store_->ReleaseLease(*lease);
      return stored.ok() ? absl::FailedPreconditionError("study " + id + " has ended")
                         : stored.status();
    }
    e.lease = *lease;
  }
  e.plan = std::move(plan);
  e.hub = std::make_shared<ProgressHub>(std::move(initial));
  e.runner = std::make_unique<StudyRunner>(*e.plan, store_, evaluator_, e.hub.get(), options_);
  if (e.lease.has_value()) {
    e.runner->SetLease(*e.lease);
    spdlog::info("event=lease_taken study={} holder={} epoch={}", id, e.lease->holder,
                 e.lease->epoch);
  }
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

bool StudyManager::Running(const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(study_id);
  return it != entries_.end() && !it->second.runner->Finished();
}

std::set<std::string> StudyManager::ToLaunchHere(const std::vector<std::string>& unfinished) {
  std::vector<std::string> free;
  for (const std::string& id : unfinished) {
    if (!Running(id)) free.push_back(id);
  }
  if (leases_.holder.empty()) return {free.begin(), free.end()};
  absl::StatusOr<std::vector<storage::Lease>> leases = store_->ListLeases();
  absl::StatusOr<std::vector<storage::ReplicaRecord>> replicas = store_->ListReplicas();
  if (!leases.ok() || !replicas.ok()) return {free.begin(), free.end()};
  const int64_t now_ms = absl::ToUnixMillis(absl::Now());
  std::set<std::string> held;
  for (const storage::Lease& l : *leases) {
    if (l.expires_at_ms > now_ms) held.insert(l.study_id);
  }
  std::vector<std::string> unheld;
  for (const std::string& id : free) {
    if (held.count(id) == 0) unheld.push_back(id);
  }
  std::set<std::string> out;
  const auto where =
      PlaceStudies(unheld, LoadsFromLeases(*replicas, *leases, leases_.holder, now_ms));
  for (const auto& [id, holder] : where) {
    if (holder == leases_.holder) out.insert(id);
  }
  return out;
}

std::shared_ptr<ProgressHub> StudyManager::Hub(const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(study_id);
  return it == entries_.end() ? nullptr : it->second.hub;
}

void StudyManager::RenewOnce() {
  // The leases to renew or release, read under the lock; the store is called outside it, and
  // what it answers is applied only to the runner it was read for (Launch may have replaced
  // a finished one meanwhile).
  struct Held {
    storage::Lease lease;
    const StudyRunner* runner;
    bool finished;
    std::chrono::steady_clock::time_point renewed_at;
  };
  std::vector<Held> held;
  {
    absl::MutexLock lock(&mu_);
    for (auto& [id, e] : entries_) {
      if (e.lease.has_value()) {
        held.push_back({*e.lease, e.runner.get(), e.runner->Finished(), e.renewed_at});
      }
    }
  }
  // The entry of `h` while it still has h's runner, else nullptr. REQUIRES: mu_ held.
  auto same_runner = [this](const Held& h) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) -> Entry* {
    auto it = entries_.find(h.lease.study_id);
    return it != entries_.end() && it->second.runner.get() == h.runner ? &it->second : nullptr;
  };
  for (const Held& h : held) {
    if (h.finished) {
      {
        absl::MutexLock lock(&mu_);
        if (same_runner(h) == nullptr) continue;
      }
      if (store_->ReleaseLease(h.lease).ok()) {
        absl::MutexLock lock(&mu_);
        if (Entry* e = same_runner(h)) e->lease.reset();
      }
      continue;
    }
    const auto asked = std::chrono::steady_clock::now();  // the new expiry counts from here
    absl::StatusOr<storage::Lease> renewed = store_->RenewLease(h.lease, leases_.ttl);
    if (storage::IsLeaseLost(renewed.status())) {
      spdlog::warn("event=lease_lost study={} holder={} epoch={} reason=\"{}\"",
                   h.lease.study_id, h.lease.holder, h.lease.epoch,
                   std::string(renewed.status().message()));
      absl::MutexLock lock(&mu_);
      if (Entry* e = same_runner(h)) {
        e->runner->Abandon();  // its next commit would be refused anyway
        e->lease.reset();
      }
    } else if (renewed.ok()) {
      {
        absl::MutexLock lock(&mu_);
        if (Entry* e = same_runner(h)) e->renewed_at = asked;
      }
      // Cancelled (or ended) through another replica, which wrote the state: stop here too.
      absl::StatusOr<storage::StudyRecord> stored = store_->GetStudy(h.lease.study_id);
      if (stored.ok() && storage::StudyEnded(stored->state)) {
        absl::MutexLock lock(&mu_);
        Entry* e = same_runner(h);
        if (e != nullptr && !e->runner->Finished()) {
          spdlog::info("event=study_ended_elsewhere study={} state={}", h.lease.study_id,
                       storage::StudyStateName(stored->state));
          e->runner->Abandon();
        }
      }
    } else if (std::chrono::steady_clock::now() - h.renewed_at < leases_.ttl) {
      // The database is away: the commits wait for it too, and are fenced when it returns.
      spdlog::warn("event=lease_renewal_failed study={} reason=\"{}\"", h.lease.study_id,
                   std::string(renewed.status().message()));
    } else {
      // Away for a whole ttl: the lease has run out, and whichever replica reaches the
      // database first takes the study (this one too, through the adopter).
      spdlog::warn("event=lease_expired_unrenewed study={} holder={} epoch={} reason=\"{}\"",
                   h.lease.study_id, h.lease.holder, h.lease.epoch,
                   std::string(renewed.status().message()));
      absl::MutexLock lock(&mu_);
      if (Entry* e = same_runner(h)) {
        e->runner->Abandon();
        e->lease.reset();
      }
    }
  }
}

void StudyManager::Announce() {
  const absl::Status s = store_->AnnounceReplica(leases_.holder, leases_.ttl);
  if (!s.ok()) {
    spdlog::warn("event=replica_announce_failed holder={} reason=\"{}\"", leases_.holder,
                 std::string(s.message()));
  }
}

void StudyManager::KeepLeases() {
  // Renewals every ttl / 3; placement looks for studies to adopt at least every second, so a
  // study placed on this replica by another starts soon after it was submitted.
  const auto renew_every = leases_.ttl / 3;
  const auto look_every = std::min<std::chrono::milliseconds>(renew_every, std::chrono::seconds(1));
  auto renewed = std::chrono::steady_clock::now();
  for (;;) {
    {
      absl::MutexLock lock(&mu_);
      if (mu_.AwaitWithTimeout(absl::Condition(&shut_down_), absl::FromChrono(look_every))) {
        return;
      }
    }
    if (std::chrono::steady_clock::now() - renewed >= renew_every - look_every / 10) {
      renewed = std::chrono::steady_clock::now();
      // Announced before the leases are renewed, so a replica that dies drops off the list
      // no later than its leases expire, and its studies are placed on the living.
      Announce();
      RenewOnce();
    }
    std::function<void()> adopt;
    {
      absl::MutexLock lock(&mu_);
      if (shut_down_) return;
      adopt = adopt_;
    }
    if (adopt) adopt();
  }
}

void StudyManager::Shutdown() {
  std::map<std::string, Entry> entries;
  {
    absl::MutexLock lock(&mu_);
    shut_down_ = true;
    entries.swap(entries_);
  }
  if (keeper_.joinable()) keeper_.join();
  // Off the list first, so no study is placed here while the runners stop.
  if (!leases_.holder.empty()) (void)store_->WithdrawReplica(leases_.holder);
  for (auto& [id, e] : entries) e.runner->Abandon();
  for (auto& [id, e] : entries) e.runner->Join();
  for (auto& [id, e] : entries) {
    if (e.lease.has_value()) (void)store_->ReleaseLease(*e.lease);
  }
}

}  // namespace sprung::coordinator
