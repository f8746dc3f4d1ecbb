// Where a restarted identification continues (docs/identification.md, "Through the
// coordinator"): the state of Identify's loop at the start of a step's screening, taken after
// the step's fit (and any removals) and before its candidates are tried. Identify hands one to
// RunControl::on_resume_point and continues from RunControl::resume_from; io/resume_json.h
// writes and reads it.
//
// A run resumed from a point returns the result an uninterrupted run returns: the loop is
// deterministic, the numbers round-trip through JSON exactly, and the series of each step are
// simulated again from its stored point (one evaluation per step, which the result's counts
// leave out, as they are not part of the identification). Pure data; thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_RESUME_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_RESUME_H_

#include <string>
#include <vector>

#include "coordinator/identification/effects.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

struct ResumePoint {
  // The completed steps, without series (Step::diagnosis empty), and each one's model with its
  // fit parameters (targets and bounds), to simulate its series again.
  std::vector<Step> steps;
  std::vector<ModelUnderTest> step_models;
  // The fitted step whose screening comes next (no candidates yet), its model and its cost.
  Step current;
  ModelUnderTest model;
  double cost = 0.0;  // FitOutcome::cost at the fitted point
  // The effects in `model`, in the order they were added, with the bounds they came with.
  std::vector<Effect> applied;
  std::vector<std::string> removed;  // taken out by elimination, never tried again
  int adds = 0;                      // effects accepted so far (removals do not give one back)
  int evaluations = 0;               // of the completed steps
  double initial_validation_error = 0.0;
};

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_RESUME_H_
