// AlgorithmDriver: a study run by an ask/tell algorithm (algorithm.h). Each generation it
// asks for candidates, evaluates them, tells the results back and commits, in one store
// transaction, the generation's evaluations, the front and the checkpoint. The commit of a
// generation overlaps the evaluation of the next: once generation N is told, N + 1 is asked
// for and sent to the workers, and N is committed meanwhile. The checkpoint of N is taken
// before N + 1 is asked for, so what is stored is exactly what a run without the overlap
// stores. Started on a study with a checkpoint, it restores the algorithm and continues with
// the next generation, so a coordinator killed at any moment loses at most the two
// generations in flight (one committing, one evaluating), which are re-evaluated identically.
// Once the algorithm is done it stores the kind's closing analyses (study_finish.h).
#ifndef SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_
#define SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/study/checkpoint_envelope.h"
#include "coordinator/study/objective_scaling.h"
#include "coordinator/study/study_driver.h"

namespace sprung::coordinator {

class AlgorithmDriver : public StudyDriver {
 public:
  absl::Status Run(StudyRun& run) override;

 private:
  // Restores the algorithm and envelope from the latest checkpoint, if any.
  absl::Status Resume(StudyRun& run);
  // The nominal design's objective values, for the objectives normalised by them.
  absl::Status EvaluateNominal(StudyRun& run);
  // What the evaluating thread reports about the worker pool (EvaluateControl::on_waiting),
  // kept for the driver's thread, which alone publishes progress and writes the state.
  struct PoolReports {
    absl::Mutex mu;
    std::vector<std::pair<bool, std::string>> waiting ABSL_GUARDED_BY(mu);
  };
  // A generation being evaluated (on its own thread) while the one before it commits.
  struct InFlight {
    std::vector<CandidatePoint> points;
    std::shared_ptr<const std::vector<sim::Candidate>> candidates;
    std::shared_ptr<PoolReports> reports;
    // Its evaluation's cancel flag: set when the run stops, or when the commit before it
    // failed (its results would be thrown away).
    std::shared_ptr<std::atomic<bool>> abort;
    std::future<absl::StatusOr<std::vector<Outcome>>> outcomes;
  };
  // Waits for the generation's outcomes, passing the pool's reports on to the run meanwhile.
  static absl::StatusOr<std::vector<Outcome>> Await(StudyRun& run, InFlight& generation);
  // A generation told to the algorithm, to be committed.
  struct Told {
    storage::GenerationCommit commit;
    int64_t evaluations = 0;
    int64_t failed = 0;
  };
  // Asks for the next generation and starts evaluating it; nullopt when the algorithm is done,
  // the run stops, or the generation would exceed the budget (`committed` evaluations so far).
  std::optional<InFlight> Launch(StudyRun& run, const EvaluateControl& control,
                                 int64_t committed);
  // Scores the generation's outcomes, tells the algorithm, and makes the commit (evaluations,
  // front, checkpoint); updates the counters the algorithm knows (generation, front, best).
  absl::StatusOr<Told> Tell(StudyRun& run, const InFlight& generation,
                            std::vector<Outcome> outcomes);
  // Stores a told generation, then counts and publishes it.
  absl::Status Commit(StudyRun& run, Told told);

  std::unique_ptr<Algorithm> algorithm_;
  bool restored_ = false;  // from a checkpoint
  // The warm start's results (algorithm space), for the hypervolume reference point.
  std::vector<PointResult> prior_results_;
  CheckpointEnvelope envelope_;
  ObjectiveScaling scaling_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_
