// The identification loop's state between steps (identify.h) and the moves that change it:
// the fit of the nominal model (step 0), the step a fit makes after the previous one, a step
// completed, and the state taken to and restored from a resume point (resume.h). Identify
// drives these in its loop; for this folder's engine only, thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_LOOP_STATE_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_LOOP_STATE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/resume.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

// The loop's state between steps: what a resume point holds, with the series.
struct LoopState {
  IdentificationResult result;              // completed steps, accepted effects
  std::vector<ModelUnderTest> step_models;  // of result.steps
  Step step;                                // fitted; its screening comes next
  FitOutcome fit;                           // step's fit
  std::vector<Effect> applied;              // result.effects' definitions, in order
  std::vector<std::string> removed;         // taken out by elimination: never tried again
  int adds = 0;
};

// The fit of the problem's own model: step 0.
absl::StatusOr<LoopState> FitNominal(const IdentificationProblem& problem, Evaluator& evaluator,
                                     const RunControl& control);

// The step a fit makes after `prev`: its figures, how the parameters both share moved, and a
// warning for each parameter of the problem's own that moved more than max_base_move.
Step NextStep(int index, const std::string& effect, bool removed, const std::string& description,
              const FitOutcome& fit, const Step& prev, const IdentificationProblem& problem);

// The current step is complete: it goes into the result and to the observer.
void CompleteStep(const RunControl& control, LoopState* s);

// The resume point of `s` (its steps without series).
ResumePoint Snapshot(const LoopState& s);

// The loop's state at `p`, its series simulated again (resume.h).
absl::StatusOr<LoopState> Restore(const IdentificationProblem& problem, const ResumePoint& p,
                                  Evaluator& evaluator, const RunControl& control);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_LOOP_STATE_H_
