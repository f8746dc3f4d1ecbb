// StudyDriver: the evaluations of one kind of study. The runner (study_runner.h) owns the
// thread, the final state and the progress hub; a driver asks for candidates, evaluates them
// through run.evaluator(), commits each batch with run.Commit and keeps run.counters()
// current. Two kinds today:
//   AlgorithmDriver       an ask/tell algorithm (search, weighting, DOE, sweep, validation),
//                         then the kind's closing analyses (algorithm_driver.h);
//   IdentificationDriver  the identification loop (identification_driver.h).
// A driver resumes from what the store holds, so a run stopped at any moment continues.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_DRIVER_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_DRIVER_H_

#include <memory>

#include "absl/status/status.h"
#include "coordinator/study/study_run.h"

namespace sprung::coordinator {

class StudyDriver {
 public:
  virtual ~StudyDriver() = default;
  // Runs until the study's evaluations are done or run.Stopping(). OK when stopped: the
  // runner tells a cancel from an abandon. Called once, on the runner's thread.
  virtual absl::Status Run(StudyRun& run) = 0;
};

// The driver for the plan's kind.
std::unique_ptr<StudyDriver> MakeStudyDriver(const StudyPlan& plan);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_DRIVER_H_
