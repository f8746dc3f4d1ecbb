// MeteredStudyStore: a StudyStore decorator that records how long each database write takes
// (sprung_db_write_seconds{op}) and counts the evaluations that reached the database
// (sprung_evaluations_total{status="ok"|"failed"}: "failed" is every status other than "ok").
// Everything else is passed through unchanged; a failed write is timed too and counted in
// sprung_db_write_errors_total{op} but its evaluations are not counted (nothing was stored).
// It also writes the coordinator's structured log lines about studies (spdlog, key=value):
// every state change (`study=ID state=running message="..."`), every generation committed
// (debug level) and every failed write (warning), so a study's life can be followed by id.
//
// Thread-safe as the wrapped store is. Borrows `inner` and `registry`; both must outlive it.
#ifndef SPRUNG_COORDINATOR_METERED_STORE_METERED_STUDY_STORE_H_
#define SPRUNG_COORDINATOR_METERED_STORE_METERED_STUDY_STORE_H_

#include <functional>
#include <map>
#include <string>

#include "coordinator/metrics/registry.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

class MeteredStudyStore : public storage::StudyStore {
 public:
  MeteredStudyStore(storage::StudyStore* inner, metrics::Registry* registry);

  absl::Status CreateStudy(const storage::StudyRecord& study) override;
  absl::StatusOr<storage::StudyRecord> GetStudy(const std::string& id) override;
  absl::StatusOr<std::vector<storage::StudyRecord>> ListStudies(const std::string& owner) override;
  absl::StatusOr<std::vector<storage::StudyRecord>> ListUnfinishedStudies() override;
  absl::Status UpdateStudyState(const std::string& id, storage::StudyState state,
                                const std::string& message) override;
  absl::Status CommitGeneration(const storage::GenerationCommit& commit) override;
  absl::StatusOr<std::optional<storage::CheckpointRecord>> LatestCheckpoint(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<storage::EvaluationRecord>> ListEvaluations(
      const std::string& study_id, const storage::EvaluationFilter& filter) override;
  absl::StatusOr<std::optional<storage::FrontRecord>> GetFront(
      const std::string& study_id, std::optional<int> generation) override;
  absl::Status SaveDecision(const std::string& study_id, const std::string& method,
                            const std::string& spec_json, const std::string& ranking_json) override;
  absl::Status SaveAnalysis(const std::string& study_id, const std::string& kind,
                            const std::string& result_json) override;
  absl::Status SaveLeasedDecision(const storage::Lease& lease, const std::string& method,
                                  const std::string& spec_json,
                                  const std::string& ranking_json) override;
  absl::Status SaveLeasedAnalysis(const storage::Lease& lease, const std::string& kind,
                                  const std::string& result_json) override;
  absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ListAnalyses(
      const std::string& study_id) override;
  absl::StatusOr<std::vector<storage::DecisionRecord>> ListDecisions(
      const std::string& study_id) override;
  // Leases pass through: they are small, and their outcome is logged where they are used.
  absl::StatusOr<storage::Lease> AcquireLease(const std::string& study_id,
                                              const std::string& holder,
                                              std::chrono::milliseconds ttl) override;
  absl::Status UpdateLeasedStudyState(const storage::Lease& lease, storage::StudyState state,
                                      const std::string& message) override;
  absl::StatusOr<storage::Lease> RenewLease(const storage::Lease& lease,
                                            std::chrono::milliseconds ttl) override;
  absl::Status ReleaseLease(const storage::Lease& lease) override;
  absl::StatusOr<std::vector<storage::Lease>> ListLeases() override;
  absl::Status AnnounceReplica(const std::string& holder, std::chrono::milliseconds ttl) override;
  absl::Status WithdrawReplica(const std::string& holder) override;
  absl::StatusOr<std::vector<storage::ReplicaRecord>> ListReplicas() override;

 private:
  struct WriteMetrics {
    metrics::Histogram* seconds;
    metrics::Counter* errors;
  };
  // Runs `write`, records its duration and failure under `op`.
  absl::Status Timed(const WriteMetrics& m, const std::function<absl::Status()>& write);

  storage::StudyStore* inner_;
  std::map<std::string, WriteMetrics> writes_;  // fixed after construction
  metrics::Counter* evaluations_ok_;
  metrics::Counter* evaluations_failed_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_METERED_STORE_METERED_STUDY_STORE_H_
