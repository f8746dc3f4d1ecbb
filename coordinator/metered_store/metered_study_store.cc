#include "coordinator/metered_store/metered_study_store.h"

#include <chrono>

#include "absl/strings/str_replace.h"
#include "spdlog/spdlog.h"

namespace sprung::coordinator {

namespace {

// A value inside a key="value" log field.
std::string Quoted(const std::string& text) {
  return absl::StrReplaceAll(text, {{"\\", "\\\\"}, {"\"", "\\\""}, {"\n", "\\n"}});
}

// 1 ms to about 16 s: a commit of a large generation on a busy server, and the retries
// around a database outage, both land inside a bucket.
std::vector<double> WriteBuckets() { return metrics::ExponentialBuckets(0.001, 2.0, 15); }

}  // namespace

MeteredStudyStore::MeteredStudyStore(storage::StudyStore* inner, metrics::Registry* registry)
    : inner_(inner),
      evaluations_ok_(registry->AddCounter("sprung_evaluations_total",
                                           "Evaluations stored in the database, by outcome",
                                           {{"status", "ok"}})),
      evaluations_failed_(registry->AddCounter(
          "sprung_evaluations_total", "Evaluations stored in the database, by outcome",
          {{"status", "failed"}})) {
  for (const char* op : {"create_study", "update_state", "commit_generation", "save_decision",
                         "save_analysis"}) {
    writes_[op] = WriteMetrics{
        registry->AddHistogram("sprung_db_write_seconds",
                               "Wall time of database writes (one transaction each), by operation",
                               WriteBuckets(), {{"op", op}}),
        registry->AddCounter("sprung_db_write_errors_total", "Database writes that failed",
                             {{"op", op}})};
  }
}

absl::Status MeteredStudyStore::Timed(const WriteMetrics& m,
                                      const std::function<absl::Status()>& write) {
  const auto start = std::chrono::steady_clock::now();
  absl::Status s = write();
  m.seconds->Observe(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (!s.ok()) m.errors->Increment();
  return s;
}

absl::Status MeteredStudyStore::CreateStudy(const storage::StudyRecord& study) {
  absl::Status s = Timed(writes_.at("create_study"), [&] { return inner_->CreateStudy(study); });
  if (s.ok()) {
    spdlog::info("study={} event=created name=\"{}\" owner={} evaluations_total={}", study.id,
                 Quoted(study.name), study.owner, study.evaluations_total);
  } else {
    spdlog::warn("study={} op=create_study error=\"{}\"", study.id, Quoted(std::string(s.message())));
  }
  return s;
}

absl::StatusOr<storage::StudyRecord> MeteredStudyStore::GetStudy(const std::string& id) {
  return inner_->GetStudy(id);
}

absl::StatusOr<std::vector<storage::StudyRecord>> MeteredStudyStore::ListStudies(
    const std::string& owner) {
  return inner_->ListStudies(owner);
}

absl::StatusOr<std::vector<storage::StudyRecord>> MeteredStudyStore::ListUnfinishedStudies() {
  return inner_->ListUnfinishedStudies();
}

absl::Status MeteredStudyStore::UpdateStudyState(const std::string& id, storage::StudyState state,
                                                 const std::string& message) {
  absl::Status s = Timed(writes_.at("update_state"),
                         [&] { return inner_->UpdateStudyState(id, state, message); });
  if (s.ok()) {
    spdlog::info("study={} state={} message=\"{}\"", id, storage::StudyStateName(state),
                 Quoted(message));
  } else {
    spdlog::warn("study={} op=update_state state={} error=\"{}\"", id,
                 storage::StudyStateName(state), Quoted(std::string(s.message())));
  }
  return s;
}

absl::Status MeteredStudyStore::UpdateLeasedStudyState(const storage::Lease& lease,
                                                       storage::StudyState state,
                                                       const std::string& message) {
  absl::Status s = Timed(writes_.at("update_state"),
                         [&] { return inner_->UpdateLeasedStudyState(lease, state, message); });
  if (s.ok()) {
    spdlog::info("study={} state={} message=\"{}\" epoch={}", lease.study_id,
                 storage::StudyStateName(state), Quoted(message), lease.epoch);
  } else {
    spdlog::warn("study={} op=update_state state={} error=\"{}\"", lease.study_id,
                 storage::StudyStateName(state), Quoted(std::string(s.message())));
  }
  return s;
}

absl::Status MeteredStudyStore::CommitGeneration(const storage::GenerationCommit& commit) {
  absl::Status s =
      Timed(writes_.at("commit_generation"), [&] { return inner_->CommitGeneration(commit); });
  if (s.ok()) {
    int64_t ok = 0;
    for (const auto& e : commit.evaluations) ok += e.status == "ok" ? 1 : 0;
    evaluations_ok_->Increment(static_cast<double>(ok));
    evaluations_failed_->Increment(static_cast<double>(commit.evaluations.size() - ok));
    spdlog::debug("study={} event=committed generation={} evaluations={} failed={}",
                  commit.study_id, commit.generation, commit.evaluations.size(),
                  commit.evaluations.size() - static_cast<size_t>(ok));
  } else {
    spdlog::warn("study={} op=commit_generation generation={} error=\"{}\"", commit.study_id,
                 commit.generation, Quoted(std::string(s.message())));
  }
  return s;
}

absl::StatusOr<std::optional<storage::CheckpointRecord>> MeteredStudyStore::LatestCheckpoint(
    const std::string& study_id) {
  return inner_->LatestCheckpoint(study_id);
}

absl::StatusOr<std::vector<storage::EvaluationRecord>> MeteredStudyStore::ListEvaluations(
    const std::string& study_id, const storage::EvaluationFilter& filter) {
  return inner_->ListEvaluations(study_id, filter);
}

absl::StatusOr<std::optional<storage::FrontRecord>> MeteredStudyStore::GetFront(
    const std::string& study_id, std::optional<int> generation) {
  return inner_->GetFront(study_id, generation);
}

absl::Status MeteredStudyStore::SaveDecision(const std::string& study_id,
                                             const std::string& method,
                                             const std::string& spec_json,
                                             const std::string& ranking_json) {
  return Timed(writes_.at("save_decision"),
               [&] { return inner_->SaveDecision(study_id, method, spec_json, ranking_json); });
}

absl::Status MeteredStudyStore::SaveAnalysis(const std::string& study_id,
                                             const std::string& kind,
                                             const std::string& result_json) {
  return Timed(writes_.at("save_analysis"),
               [&] { return inner_->SaveAnalysis(study_id, kind, result_json); });
}

absl::Status MeteredStudyStore::SaveLeasedDecision(const storage::Lease& lease,
                                                   const std::string& method,
                                                   const std::string& spec_json,
                                                   const std::string& ranking_json) {
  return Timed(writes_.at("save_decision"), [&] {
    return inner_->SaveLeasedDecision(lease, method, spec_json, ranking_json);
  });
}

absl::Status MeteredStudyStore::SaveLeasedAnalysis(const storage::Lease& lease,
                                                   const std::string& kind,
                                                   const std::string& result_json) {
  return Timed(writes_.at("save_analysis"),
               [&] { return inner_->SaveLeasedAnalysis(lease, kind, result_json); });
}

absl::StatusOr<std::vector<std::pair<std::string, std::string>>> MeteredStudyStore::ListAnalyses(
    const std::string& study_id) {
  return inner_->ListAnalyses(study_id);
}

absl::StatusOr<std::vector<storage::DecisionRecord>> MeteredStudyStore::ListDecisions(
    const std::string& study_id) {
  return inner_->ListDecisions(study_id);
}

absl::StatusOr<storage::Lease> MeteredStudyStore::AcquireLease(const std::string& study_id,
                                                               const std::string& holder,
                                                               std::chrono::milliseconds ttl) {
  return inner_->AcquireLease(study_id, holder, ttl);
}

absl::StatusOr<storage::Lease> MeteredStudyStore::RenewLease(const storage::Lease& lease,
                                                             std::chrono::milliseconds ttl) {
  return inner_->RenewLease(lease, ttl);
}

absl::Status MeteredStudyStore::ReleaseLease(const storage::Lease& lease) {
  return inner_->ReleaseLease(lease);
}

absl::StatusOr<std::vector<storage::Lease>> MeteredStudyStore::ListLeases() {
  return inner_->ListLeases();
}

absl::Status MeteredStudyStore::AnnounceReplica(const std::string& holder,
                                                std::chrono::milliseconds ttl) {
  return inner_->AnnounceReplica(holder, ttl);
}

absl::Status MeteredStudyStore::WithdrawReplica(const std::string& holder) {
  return inner_->WithdrawReplica(holder);
}

absl::StatusOr<std::vector<storage::ReplicaRecord>> MeteredStudyStore::ListReplicas() {
  return inner_->ListReplicas();
}

}  // namespace sprung::coordinator
