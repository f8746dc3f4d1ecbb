// Error-controlled linearly implicit steps for stiff models: the Rosenbrock-W method ROS34PW2
// of Rang and Angermann ("New Rosenbrock W-methods of order 3 for partial differential
// algebraic equations of index 1", BIT 45(4), 2005): four stages, order 3 with an embedded
// order-2 solution for the error estimate, L-stable (a mode far faster than the step is damped
// out, not amplified) and stiffly accurate. As a W-method it keeps its order with an
// approximate Jacobian, so the time derivative of the inputs is not needed.
//
// Each step forms the Jacobian J of the right-hand side by forward differences (one evaluation
// per state), factorises I - gamma h J once (LU with partial pivoting) and solves it for each
// stage. Step control is that of the adaptive method (adaptive_step.h): the RMS over the state
// of err_i / (atol + rtol max(|y_i|, |y1_i|)) at most 1, the step scaled by 0.9 err^(-1/3)
// within [0.2, 6], never longer than the sample interval (or options.adaptive_max_step).
// Samples come from the cubic Hermite interpolant of each step (its ends and their
// derivatives), one order above the method's. Element resets (AfterStep) run after each
// accepted step.
//
// Cost per step: 4 + size() evaluations of the right-hand side and an LU of size() squared, so
// it pays only where stability, not accuracy, bounds an explicit step: a stop or mount whose
// stiffness makes h |lambda| large at the steps accuracy would allow.
//
// Deterministic: the same model, inputs and options give bit-identical samples. Its working
// arrays are sized once, before the loop.
#ifndef SPRUNG_WORKER_SIM_SOLVER_IMPLICIT_STEP_H_
#define SPRUNG_WORKER_SIM_SOLVER_IMPLICIT_STEP_H_

#include <cstdint>
#include <vector>

#include "worker/sim/solver/adaptive_step.h"
#include "worker/sim/solver/model_rhs.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {

// Integrates to the last of `samples` sample times k / sample_rate and passes every sample to
// `sink` in order: from t = 0 (sample 0 included) when start is null, else from *start
// (samples before start->next_sample were written by the caller). `summary` carries the
// caller's counts; the implicit steps add to steps, rejected_steps and implicit_steps.
// With `hand_back`, the run stops early once the model is soft (h |lambda| <= 3.25 for the
// estimated spectral radius of the Jacobian, 6 accepted steps in a row), fills *hand_back and
// sets *handed_back; the caller continues with explicit steps from there.
SimulationSummary IntegrateImplicit(ModelRhs& rhs, std::int64_t samples, double sample_rate,
                                    const SolverOptions& options, const SampleSink& sink,
                                    const HandOver* start = nullptr,
                                    SimulationSummary summary = {},
                                    HandOver* hand_back = nullptr, bool* handed_back = nullptr);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_IMPLICIT_STEP_H_
