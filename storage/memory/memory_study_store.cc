#include "storage/memory/memory_study_store.h"

#include <algorithm>
#include <chrono>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "nlohmann/json.hpp"
#include "storage/validation.h"

namespace sprung::storage {
namespace {

int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

absl::Status NotFound(const std::string& id) {
  return absl::NotFoundError(absl::StrCat("no study \"", id, "\""));
}

// PostgreSQL refuses invalid JSON in jsonb columns; so does the fake.
absl::Status CheckJson(const char* field, const std::string& text) {
  if (!nlohmann::json::accept(text)) {
    return absl::InvalidArgumentError(absl::StrCat(field, " is not valid JSON"));
  }
  return absl::OkStatus();
}

bool IsTerminal(StudyState s) {
  return s == StudyState::kCompleted || s == StudyState::kFailed || s == StudyState::kCancelled;
}

// The same rules as kUpdateStudyState (storage/postgres/queries.h).
void SetState(StudyRecord& r, StudyState state, const std::string& message) {
  if (state == StudyState::kRunning && r.started_at_ms == 0) r.started_at_ms = NowMs();
  if (IsTerminal(state)) {
    if (r.finished_at_ms == 0) r.finished_at_ms = NowMs();
  } else {
    r.finished_at_ms = 0;
  }
  r.state = state;
  r.message = message;
}

}  // namespace

MemoryStudyStore::Study* MemoryStudyStore::Find(const std::string& id) {
  auto it = studies_.find(id);
  return it == studies_.end() ? nullptr : &it->second;
}

absl::Status MemoryStudyStore::CreateStudy(const StudyRecord& study) {
  SPRUNG_RETURN_IF_ERROR(ValidateNewStudy(study));
  if (!study.spec_json.empty()) SPRUNG_RETURN_IF_ERROR(CheckJson("spec_json", study.spec_json));
  absl::MutexLock lock(&mu_);
  if (studies_.contains(study.id)) {
    return absl::AlreadyExistsError(absl::StrCat("study \"", study.id, "\" already exists"));
  }
  Study& stored = studies_[study.id];
  stored.record = study;
  // What the store fills in, whatever the caller passed (as in PostgreSQL).
  stored.record.created_at_ms = NowMs();
  stored.record.started_at_ms = 0;
  stored.record.finished_at_ms = 0;
  stored.record.evaluations_done = 0;
  stored.record.evaluations_failed = 0;
  stored.record.generation = -1;
  stored.seq = next_seq_++;
  return absl::OkStatus();
}

absl::StatusOr<StudyRecord> MemoryStudyStore::GetStudy(const std::string& id) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(id);
  if (study == nullptr) return NotFound(id);
  return study->record;
}

std::vector<StudyRecord> MemoryStudyStore::SortedBySeq(bool newest_first, bool unfinished_only,
                                                       const std::string& owner) const {
  std::vector<const Study*> picked;
  for (const auto& [id, study] : studies_) {
    if (!owner.empty() && study.record.owner != owner) continue;
    if (unfinished_only && IsTerminal(study.record.state)) continue;
    picked.push_back(&study);
  }
  std::sort(picked.begin(), picked.end(), [&](const Study* a, const Study* b) {
    return newest_first ? a->seq > b->seq : a->seq < b->seq;
  });
  std::vector<StudyRecord> out;
  for (const Study* study : picked) out.push_back(study->record);
  return out;
}

absl::StatusOr<std::vector<StudyRecord>> MemoryStudyStore::ListStudies(const std::string& owner) {
  absl::MutexLock lock(&mu_);
  return SortedBySeq(/*newest_first=*/true, /*unfinished_only=*/false, owner);
}

absl::StatusOr<std::vector<StudyRecord>> MemoryStudyStore::ListUnfinishedStudies() {
  absl::MutexLock lock(&mu_);
  return SortedBySeq(/*newest_first=*/false, /*unfinished_only=*/true, "");
}

absl::Status MemoryStudyStore::UpdateStudyState(const std::string& id, StudyState state,
                                                const std::string& message) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(id);
  if (study == nullptr) return NotFound(id);
  SetState(study->record, state, message);
  return absl::OkStatus();
}

absl::Status MemoryStudyStore::CommitGeneration(const GenerationCommit& commit) {
  SPRUNG_RETURN_IF_ERROR(ValidateGenerationCommit(commit));
  absl::MutexLock lock(&mu_);
  Study* study = Find(commit.study_id);
  if (study == nullptr) return NotFound(commit.study_id);
  if (commit.lease.has_value()) {
    const std::optional<Lease> stored = StoredLease(commit.study_id);
    if (!SameLease(*commit.lease, stored)) return LeaseLostError(*commit.lease, stored);
  }
  // Validation and the lease above are the only ways to fail, so from here on everything is applied: all or
  // nothing, as in one transaction.
  const int64_t now = NowMs();
  for (const EvaluationRecord& e : commit.evaluations) {
    auto [it, inserted] = study->evaluations.try_emplace(e.eval_id, e);
    if (!inserted) continue;  // stored by an earlier attempt: keep the first
    it->second.created_at_ms = now;
    ++study->record.evaluations_done;
    if (e.status != "ok") ++study->record.evaluations_failed;
  }
  if (commit.front.has_value()) study->fronts[commit.generation] = *commit.front;
  if (commit.checkpoint.has_value()) study->checkpoints[commit.generation] = *commit.checkpoint;
  study->record.generation = std::max(study->record.generation, commit.generation);
  if (commit.state.has_value() && !(commit.lease.has_value() && StudyEnded(study->record.state))) {
    SetState(study->record, commit.state->state, commit.state->message);
  }
  return absl::OkStatus();
}

absl::StatusOr<Lease> MemoryStudyStore::AcquireLease(const std::string& study_id,
                                                     const std::string& holder,
                                                     std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(holder, ttl));
  absl::MutexLock lock(&mu_);
  if (Find(study_id) == nullptr) return NotFound(study_id);
  const int64_t now = NowMs();
  auto [it, fresh] = leases_.try_emplace(study_id, Lease{study_id, holder, 1, 0});
  Lease& lease = it->second;
  if (!fresh && lease.holder != holder) {
    if (lease.expires_at_ms > now) return LeaseHeldError(lease);
    lease.holder = holder;
    ++lease.epoch;
  }
  lease.expires_at_ms = now + ttl.count();
  return lease;
}

absl::Status MemoryStudyStore::UpdateLeasedStudyState(const Lease& lease, StudyState state,
                                                      const std::string& message) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(lease.study_id);
  if (study == nullptr) return NotFound(lease.study_id);
  const std::optional<Lease> stored = StoredLease(lease.study_id);
  if (!SameLease(lease, stored)) return LeaseLostError(lease, stored);
  if (!StudyEnded(study->record.state)) SetState(study->record, state, message);
  return absl::OkStatus();
}

absl::StatusOr<Lease> MemoryStudyStore::RenewLease(const Lease& mine,
                                                   std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(mine.holder, ttl));
  absl::MutexLock lock(&mu_);
  const std::optional<Lease> stored = StoredLease(mine.study_id);
  if (!SameLease(mine, stored)) return LeaseLostError(mine, stored);
  Lease& lease = leases_.at(mine.study_id);
  lease.expires_at_ms = NowMs() + ttl.count();
  return lease;
}

absl::Status MemoryStudyStore::ReleaseLease(const Lease& mine) {
  absl::MutexLock lock(&mu_);
  if (!SameLease(mine, StoredLease(mine.study_id))) return absl::OkStatus();
  Lease& lease = leases_.at(mine.study_id);
  lease.expires_at_ms = std::min(lease.expires_at_ms, NowMs());
  return absl::OkStatus();
}

absl::StatusOr<std::vector<Lease>> MemoryStudyStore::ListLeases() {
  absl::MutexLock lock(&mu_);
  std::vector<Lease> out;
  for (const auto& [id, lease] : leases_) out.push_back(lease);
  return out;
}

absl::Status MemoryStudyStore::AnnounceReplica(const std::string& holder,
                                              std::chrono::milliseconds ttl) {
  SPRUNG_RETURN_IF_ERROR(ValidateLeaseRequest(holder, ttl));
  absl::MutexLock lock(&mu_);
  replicas_[holder] = NowMs() + ttl.count();
  return absl::OkStatus();
}

absl::Status MemoryStudyStore::WithdrawReplica(const std::string& holder) {
  absl::MutexLock lock(&mu_);
  replicas_.erase(holder);
  return absl::OkStatus();
}

absl::StatusOr<std::vector<ReplicaRecord>> MemoryStudyStore::ListReplicas() {
  absl::MutexLock lock(&mu_);
  const int64_t now = NowMs();
  std::vector<ReplicaRecord> out;
  for (const auto& [holder, expires] : replicas_) {
    if (expires > now) out.push_back({holder, expires});
  }
  return out;
}

std::optional<Lease> MemoryStudyStore::StoredLease(const std::string& study_id) const {
  auto it = leases_.find(study_id);
  return it == leases_.end() ? std::nullopt : std::optional<Lease>(it->second);
}

absl::StatusOr<std::optional<CheckpointRecord>> MemoryStudyStore::LatestCheckpoint(
    const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  if (study->checkpoints.empty()) return std::optional<CheckpointRecord>();
  return std::optional<CheckpointRecord>(study->checkpoints.rbegin()->second);
}

absl::StatusOr<std::vector<EvaluationRecord>> MemoryStudyStore::ListEvaluations(
    const std::string& study_id, const EvaluationFilter& filter) {
  if (filter.limit < 0) return absl::InvalidArgumentError("EvaluationFilter.limit must be >= 0");
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  std::vector<EvaluationRecord> out;
  for (auto it = study->evaluations.upper_bound(filter.after_eval_id);
       it != study->evaluations.end(); ++it) {
    if (filter.limit > 0 && static_cast<int64_t>(out.size()) >= filter.limit) break;
    const EvaluationRecord& e = it->second;
    if (filter.generation.has_value() && e.generation != *filter.generation) continue;
    if (filter.status.has_value() && e.status != *filter.status) continue;
    out.push_back(e);
  }
  return out;
}

absl::StatusOr<std::optional<FrontRecord>> MemoryStudyStore::GetFront(
    const std::string& study_id, std::optional<int> generation) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  if (generation.has_value()) {
    auto it = study->fronts.find(*generation);
    if (it == study->fronts.end()) return std::optional<FrontRecord>();
    return std::optional<FrontRecord>(it->second);
  }
  if (study->fronts.empty()) return std::optional<FrontRecord>();
  return std::optional<FrontRecord>(study->fronts.rbegin()->second);
}

absl::Status MemoryStudyStore::AddDecision(const std::string& study_id, const Lease* fence,
                                           const std::string& method,
                                           const std::string& spec_json,
                                           const std::string& ranking_json) {
  SPRUNG_RETURN_IF_ERROR(CheckJson("decision spec", spec_json));
  SPRUNG_RETURN_IF_ERROR(CheckJson("decision ranking", ranking_json));
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  if (fence != nullptr && !SameLease(*fence, StoredLease(study_id))) {
    return LeaseLostError(*fence, StoredLease(study_id));
  }
  study->decisions.push_back({method, spec_json, ranking_json});
  return absl::OkStatus();
}

absl::Status MemoryStudyStore::AddAnalysis(const std::string& study_id, const Lease* fence,
                                           const std::string& kind,
                                           const std::string& result_json) {
  SPRUNG_RETURN_IF_ERROR(CheckJson("analysis result", result_json));
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  if (fence != nullptr && !SameLease(*fence, StoredLease(study_id))) {
    return LeaseLostError(*fence, StoredLease(study_id));
  }
  study->analyses.emplace_back(kind, result_json);
  return absl::OkStatus();
}

absl::Status MemoryStudyStore::SaveDecision(const std::string& study_id, const std::string& method,
                                            const std::string& spec_json,
                                            const std::string& ranking_json) {
  return AddDecision(study_id, nullptr, method, spec_json, ranking_json);
}

absl::Status MemoryStudyStore::SaveAnalysis(const std::string& study_id, const std::string& kind,
                                            const std::string& result_json) {
  return AddAnalysis(study_id, nullptr, kind, result_json);
}

absl::Status MemoryStudyStore::SaveLeasedDecision(const Lease& lease, const std::string& method,
                                                  const std::string& spec_json,
                                                  const std::string& ranking_json) {
  return AddDecision(lease.study_id, &lease, method, spec_json, ranking_json);
}

absl::Status MemoryStudyStore::SaveLeasedAnalysis(const Lease& lease, const std::string& kind,
                                                  const std::string& result_json) {
  return AddAnalysis(lease.study_id, &lease, kind, result_json);
}

absl::StatusOr<std::vector<std::pair<std::string, std::string>>> MemoryStudyStore::ListAnalyses(
    const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  return study->analyses;
}

absl::StatusOr<std::vector<DecisionRecord>> MemoryStudyStore::ListDecisions(
    const std::string& study_id) {
  absl::MutexLock lock(&mu_);
  Study* study = Find(study_id);
  if (study == nullptr) return NotFound(study_id);
  return study->decisions;
}

}  // namespace sprung::storage
