// MemoryStudyStore: an in-memory StudyStore for unit tests of the layers above storage.
//
// Same contract as PostgresStudyStore (the shared suite in storage/testing checks both):
// ALREADY_EXISTS / NOT_FOUND, idempotent CommitGeneration that stores all or nothing, the same
// orderings, JSON values checked for validity. Nothing survives the object; never use it for
// anything a user runs.
//
// Thread safety: safe for concurrent use; one mutex guards everything.
#ifndef SPRUNG_STORAGE_MEMORY_MEMORY_STUDY_STORE_H_
#define SPRUNG_STORAGE_MEMORY_MEMORY_STUDY_STORE_H_

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"
#include "storage/study_store.h"

namespace sprung::storage {

class MemoryStudyStore final : public StudyStore {
 public:
  MemoryStudyStore() = default;

  absl::Status CreateStudy(const StudyRecord& study) override;
  absl::StatusOr<StudyRecord> GetStudy(const std::string& id) override;
  absl::StatusOr<std::vector<StudyRecord>> ListStudies(const std::string& owner) override;
  absl::StatusOr<std::vector<StudyRecord>> ListUnfinishedStudies() override;
  absl::Status UpdateStudyState(const std::string& id, StudyState state,
                                const std::string& message) override;
  absl::Status CommitGeneration(const GenerationCommit& commit) override;
  absl::StatusOr<std::optional<CheckpointRecord>> LatestCheckpoint(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<EvaluationRecord>> ListEvaluations(
      const std::string& study_id, const EvaluationFilter& filter) override;
  absl::StatusOr<std::optional<FrontRecord>> GetFront(const std::string& study_id,
                                                      std::optional<int> generation) override;
  absl::Status SaveDecision(const std::string& study_id, const std::string& method,
                            const std::string& spec_json, const std::string& ranking_json) override;
  absl::Status SaveAnalysis(const std::string& study_id, const std::string& kind,
                            const std::string& result_json) override;
  absl::Status SaveLeasedDecision(const Lease& lease, const std::string& method,
                                  const std::string& spec_json,
                                  const std::string& ranking_json) override;
  absl::Status SaveLeasedAnalysis(const Lease& lease, const std::string& kind,
                                  const std::string& result_json) override;
  absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ListAnalyses(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<DecisionRecord>> ListDecisions(const std::string& study_id) override;
  absl::StatusOr<Lease> AcquireLease(const std::string& study_id, const std::string& holder,
                                     std::chrono::milliseconds ttl) override;
  absl::Status UpdateLeasedStudyState(const Lease& lease, StudyState state,
                                      const std::string& message) override;
  absl::StatusOr<Lease> RenewLease(const Lease& lease, std::chrono::milliseconds ttl) override;
  absl::Status ReleaseLease(const Lease& lease) override;
  absl::StatusOr<std::vector<Lease>> ListLeases() override;
  absl::Status AnnounceReplica(const std::string& holder, std::chrono::milliseconds ttl) override;
  absl::Status WithdrawReplica(const std::string& holder) override;
  absl::StatusOr<std::vector<ReplicaRecord>> ListReplicas() override;

 private:
  struct Study {
    StudyRecord record;
    int64_t seq = 0;  // creation order
    std::map<int64_t, EvaluationRecord> evaluations;
    std::map<int, FrontRecord> fronts;
    std::map<int, CheckpointRecord> checkpoints;
    std::vector<std::pair<std::string, std::string>> analyses;
    std::vector<DecisionRecord> decisions;
  };

  Study* Find(const std::string& id) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // Save*, fenced by `fence` when it is not null.
  absl::Status AddDecision(const std::string& study_id, const Lease* fence,
                           const std::string& method, const std::string& spec_json,
                           const std::string& ranking_json);
  absl::Status AddAnalysis(const std::string& study_id, const Lease* fence,
                           const std::string& kind, const std::string& result_json);
  std::optional<Lease> StoredLease(const std::string& study_id) const
      ABSL_SHARED_LOCKS_REQUIRED(mu_);
  std::vector<StudyRecord> SortedBySeq(bool newest_first, bool unfinished_only,
                                       const std::string& owner) const
      ABSL_SHARED_LOCKS_REQUIRED(mu_);

  absl::Mutex mu_;
  std::map<std::string, Study> studies_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, Lease> leases_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, int64_t> replicas_ ABSL_GUARDED_BY(mu_);  // holder -> expires_at_ms
  int64_t next_seq_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace sprung::storage

#endif  // SPRUNG_STORAGE_MEMORY_MEMORY_STUDY_STORE_H_
