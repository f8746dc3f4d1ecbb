// IdentificationDriver: an identification study (docs/identification.md). The engine's loop
// runs through the study's evaluator; every batch it evaluates is committed as one
// generation (its evaluations with fit_error and validation_error, the best-fitting
// evaluation so far as the front), each completed step is saved as an "identification_step"
// analysis, the loop's state at the start of every step's screening as an
// "identification_resume" analysis (resume.h), and the whole result, with its series, as
// "identification" at the end.
//
// After a coordinator restart the loop continues from the last resume point saved: only the
// screening it was in is done again, its new evaluations numbered after the stored ones, and
// the steps saved since that point are not saved again. A study stopped before its first
// resume point (during the nominal fit) starts again from the beginning: the loop is
// deterministic, so the re-run asks for the same points in the same order, their evaluation
// ids repeat and the store keeps each once. A study whose result was saved is not run again.
#ifndef SPRUNG_COORDINATOR_STUDY_IDENTIFICATION_DRIVER_H_
#define SPRUNG_COORDINATOR_STUDY_IDENTIFICATION_DRIVER_H_

#include "coordinator/study/study_driver.h"

namespace sprung::coordinator {

class IdentificationDriver : public StudyDriver {
 public:
  // REQUIRES: run.plan().identification() is set.
  absl::Status Run(StudyRun& run) override;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_IDENTIFICATION_DRIVER_H_
