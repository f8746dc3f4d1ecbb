// AlgorithmDriver: a study run by an ask/tell algorithm (algorithm.h). Each generation it
// asks for candidates, evaluates them, tells the results back and commits, in one store
// transaction, the generation's evaluations, the front and the checkpoint. Started on a
// study with a checkpoint, it restores the algorithm and continues with the next generation,
// so a coordinator killed at any moment loses at most the generation in flight, which is
// re-evaluated identically. Once the algorithm is done it stores the kind's closing analyses
// (study_finish.h).
#ifndef SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_
#define SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_

#include <memory>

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
  // Evaluates, tells and commits one generation.
  absl::Status RunGeneration(StudyRun& run, const std::vector<CandidatePoint>& points,
                             const EvaluateControl& control);

  std::unique_ptr<Algorithm> algorithm_;
  bool restored_ = false;  // from a checkpoint
  // The warm start's results (algorithm space), for the hypervolume reference point.
  std::vector<PointResult> prior_results_;
  CheckpointEnvelope envelope_;
  ObjectiveScaling scaling_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_ALGORITHM_DRIVER_H_
