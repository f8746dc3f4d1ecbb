// Guards shared by the error-controlled methods (adaptive_step.h, implicit_step.h): the checks
// before each step and after each accepted one that end a run with a reason.
#ifndef SPRUNG_WORKER_SIM_SOLVER_STEP_CONTROL_H_
#define SPRUNG_WORKER_SIM_SOLVER_STEP_CONTROL_H_

#include <string_view>

#include "worker/sim/solver/model_rhs.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {

// Before a step of *h from t towards t_end: false, with the summary's termination and message
// set, when the run has taken options.max_steps steps or the step fell below about 45 units in
// the last place of t (t + h would round back onto t). A step that would leave a sliver before
// the end is stretched to the end (*last). `method` names the steps in the message.
bool StepAllowed(const SolverOptions& options, std::string_view method, double t, double t_end,
                 double interval, double* h, bool* last, SimulationSummary* summary);

// After an accepted step: true, with the summary's termination and message set, when the state
// y at t is non-finite or beyond options.max_displacement.
bool DivergedAt(const ModelRhs& rhs, const double* y, double t, const SolverOptions& options,
                SimulationSummary* summary);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_STEP_CONTROL_H_
