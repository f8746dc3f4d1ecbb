// StudyStore: where studies, evaluations, fronts, checkpoints, decisions and analyses live.
// The only place SQL lives is behind this interface (storage/postgres); storage/memory holds
// an in-memory fake for unit tests of the layers above. Implementations are safe for
// concurrent use from several threads.
//
// Writes are idempotent: committing the same generation twice stores each evaluation once
// (keyed on study id and evaluation id) and replaces that generation's front and checkpoint.
#ifndef SPRUNG_STORAGE_STUDY_STORE_H_
#define SPRUNG_STORAGE_STUDY_STORE_H_

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace sprung::storage {

enum class StudyState { kPending, kRunning, kWaiting, kCompleted, kFailed, kCancelled };

// "pending", "running", ... (the text stored in the database).
const char* StudyStateName(StudyState state);
absl::StatusOr<StudyState> ParseStudyState(const std::string& name);

struct StudyRecord {
  std::string id;           // chosen by the caller; unique
  std::string name;
  std::string owner;
  std::string spec;         // the StudySpec as serialised protobuf bytes
  std::string spec_json;    // the same spec as JSON, for people and SQL queries
  StudyState state = StudyState::kPending;
  std::string message;      // why it is waiting, failed or cancelled
  int64_t created_at_ms = 0;   // unix ms; filled by the store
  int64_t started_at_ms = 0;   // 0 when not yet
  int64_t finished_at_ms = 0;
  int64_t evaluations_done = 0;    // rows in evaluations
  int64_t evaluations_failed = 0;  // rows with status other than "ok"
  int64_t evaluations_total = 0;   // the study's budget as given at creation
  int generation = -1;             // last committed generation (-1: none)
};

// What a surrogate model forecast for an evaluation's objectives when it proposed the point,
// in the objectives' raw units (as `objectives`): one mean and one standard deviation each.
struct PredictionRecord {
  std::vector<double> mean;
  std::vector<double> sd;
};

struct EvaluationRecord {
  int64_t eval_id = 0;
  int generation = 0;
  int island = 0;
  // An identification study's loop step (0: the nominal model); unset for every other kind.
  std::optional<int> step;
  std::map<std::string, double> params;
  std::vector<double> objectives;
  std::vector<double> constraints;
  std::map<std::string, double> metrics;
  std::string status;       // "ok", "invalid", "failed"
  std::string error;
  std::string worker;
  double sim_ms = 0.0;
  int64_t created_at_ms = 0;  // filled by the store
  // Set only for points a model-based algorithm (bayesian) chose.
  std::optional<PredictionRecord> prediction;
};

struct FrontRecord {
  int generation = 0;
  std::vector<int64_t> eval_ids;
  double hypervolume = 0.0;
};

struct CheckpointRecord {
  int generation = 0;
  std::string state;        // Algorithm::Checkpoint() bytes
};

// The right to run a study, for coordinators sharing one database (docs/storage.md,
// "Leases"). At most one holder at a time; `epoch` is the fencing token: it grows by one each
// time the study changes holder, so a write carrying an older epoch comes from a holder that
// lost the study and is refused, even if that holder never noticed (paused, partitioned).
struct Lease {
  std::string study_id;
  std::string holder;         // the coordinator replica's id
  int64_t epoch = 0;          // >= 1
  int64_t expires_at_ms = 0;  // unix ms, by the store's clock (the database's, for PostgreSQL)
};

// A coordinator replica that announced itself and has not let its announcement run out: the
// replicas that new and orphaned studies are placed on (docs/storage.md, "Replicas").
struct ReplicaRecord {
  std::string holder;         // the replica's id, as in its leases
  int64_t expires_at_ms = 0;  // unix ms, by the store's clock
};

// Everything one generation produced, written in one transaction.
struct GenerationCommit {
  std::string study_id;
  int generation = 0;
  std::vector<EvaluationRecord> evaluations;
  std::optional<FrontRecord> front;
  // Unset: the generation stores no checkpoint and LatestCheckpoint stays as it was (an
  // identification study resumes from its analyses, not from a checkpoint).
  std::optional<CheckpointRecord> checkpoint;
  // When set, the study's state and message change in the same transaction, with the rules of
  // UpdateStudyState. A runner whose last state write failed while the database was away puts
  // it here, so no reader ever sees the new generation next to the stale state.
  struct StateChange {
    StudyState state = StudyState::kRunning;
    std::string message;
  };
  std::optional<StateChange> state;
  // When set, the commit is fenced: it is stored only while the study's lease still has this
  // holder and epoch (expired or not: only a new holder ends the right), else
  // FAILED_PRECONDITION naming who holds it now, and nothing is stored. Its `state` then
  // follows UpdateLeasedStudyState's rule: an ended study keeps its state.
  std::optional<Lease> lease;
};

// A stored decision: the method ("topsis"), what was asked and the ranking, both JSON.
struct DecisionRecord {
  std::string method;
  std::string spec_json;
  std::string ranking_json;
};

struct EvaluationFilter {
  std::optional<int> generation;
  std::optional<std::string> status;
  int64_t after_eval_id = -1;   // keyset pagination: eval_id > after_eval_id
  int64_t limit = 0;            // 0: no limit
};

class StudyStore {
 public:
  virtual ~StudyStore() = default;

  // ALREADY_EXISTS when the id is taken.
  virtual absl::Status CreateStudy(const StudyRecord& study) = 0;
  // NOT_FOUND when unknown.
  virtual absl::StatusOr<StudyRecord> GetStudy(const std::string& id) = 0;
  // All studies (of `owner` when non-empty), newest first.
  virtual absl::StatusOr<std::vector<StudyRecord>> ListStudies(const std::string& owner) = 0;
  // Studies in a state that must be resumed at start (pending, running, waiting).
  virtual absl::StatusOr<std::vector<StudyRecord>> ListUnfinishedStudies() = 0;
  // Sets state and message; started_at / finished_at are set on entering running / a
  // terminal state. NOT_FOUND when unknown.
  virtual absl::Status UpdateStudyState(const std::string& id, StudyState state,
                                        const std::string& message) = 0;

  // One transaction: the evaluations (idempotent on eval_id), the front and the checkpoint of
  // the generation (each when given). On failure nothing of it is stored.
  virtual absl::Status CommitGeneration(const GenerationCommit& commit) = 0;

  virtual absl::StatusOr<std::optional<CheckpointRecord>> LatestCheckpoint(
      const std::string& study_id) = 0;
  virtual absl::StatusOr<std::vector<EvaluationRecord>> ListEvaluations(
      const std::string& study_id, const EvaluationFilter& filter) = 0;
  // The front of `generation`, or the latest when nullopt; nullopt when none stored.
  virtual absl::StatusOr<std::optional<FrontRecord>> GetFront(
      const std::string& study_id, std::optional<int> generation) = 0;

  // Leases (see Lease). AcquireLease gives `holder` the study for `ttl` when it has no lease,
  // when its lease has expired (a new epoch) or when `holder` holds it already (renewed, the
  // same epoch). FAILED_PRECONDITION "... leased to B until T" while another holder's lease
  // runs; NOT_FOUND for an unknown study; INVALID_ARGUMENT for an empty holder or ttl <= 0.
  virtual absl::StatusOr<Lease> AcquireLease(const std::string& study_id,
                                             const std::string& holder,
                                             std::chrono::milliseconds ttl) = 0;
  // UpdateStudyState fenced by `lease` (the lease's study): FAILED_PRECONDITION "lease
  // lost: ..." once another replica holds it, and nothing written. A study already ended
  // (completed, failed, cancelled; e.g. cancelled through another replica) keeps its state:
  // OK, nothing written. NOT_FOUND when unknown.
  virtual absl::Status UpdateLeasedStudyState(const Lease& lease, StudyState state,
                                              const std::string& message) = 0;
  // Extends `lease` by `ttl` from now, as long as nobody took the study over (even after it
  // expired); FAILED_PRECONDITION "lease lost: ..." naming the new holder otherwise.
  virtual absl::StatusOr<Lease> RenewLease(const Lease& lease, std::chrono::milliseconds ttl) = 0;
  // Ends `lease` now, so another holder may take the study at once; the epoch is kept. A lease
  // already lost is left as it is (OK).
  virtual absl::Status ReleaseLease(const Lease& lease) = 0;
  // Every lease stored, expired ones included, by study id.
  virtual absl::StatusOr<std::vector<Lease>> ListLeases() = 0;

  // Replicas (see ReplicaRecord). AnnounceReplica lists `holder` as live for `ttl` from now
  // (again: later); INVALID_ARGUMENT for an empty holder or ttl <= 0. WithdrawReplica takes
  // it off at once (unknown: OK). ListReplicas gives the live ones, by holder.
  virtual absl::Status AnnounceReplica(const std::string& holder,
                                       std::chrono::milliseconds ttl) = 0;
  virtual absl::Status WithdrawReplica(const std::string& holder) = 0;
  virtual absl::StatusOr<std::vector<ReplicaRecord>> ListReplicas() = 0;

  // A decision (TOPSIS pick, ...) or an analysis (DOE table, identification report) as JSON.
  virtual absl::Status SaveDecision(const std::string& study_id, const std::string& method,
                                    const std::string& spec_json,
                                    const std::string& ranking_json) = 0;
  virtual absl::Status SaveAnalysis(const std::string& study_id, const std::string& kind,
                                    const std::string& result_json) = 0;
  // The same, fenced by `lease` (the lease's study) as UpdateLeasedStudyState is: refused
  // with "lease lost: ..." and nothing written once another replica holds the study.
  virtual absl::Status SaveLeasedDecision(const Lease& lease, const std::string& method,
                                          const std::string& spec_json,
                                          const std::string& ranking_json) = 0;
  virtual absl::Status SaveLeasedAnalysis(const Lease& lease, const std::string& kind,
                                          const std::string& result_json) = 0;
  // (kind, result JSON) in the order saved. NOT_FOUND when the study is unknown.
  virtual absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ListAnalyses(
      const std::string& study_id) = 0;
  // Decisions in the order saved. NOT_FOUND when the study is unknown.
  virtual absl::StatusOr<std::vector<DecisionRecord>> ListDecisions(
      const std::string& study_id) = 0;
};

}  // namespace sprung::storage

#endif  // SPRUNG_STORAGE_STUDY_STORE_H_
