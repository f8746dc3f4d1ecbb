// Error-controlled integration: the Dormand-Prince 5(4) pair (Dormand and Prince, "A family of
// embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6(1), 1980) with the first-same-as-last
// stage, PI step-size control and Shampine's free fourth-order dense output, as in Hairer,
// Norsett and Wanner, "Solving Ordinary Differential Equations I", 2nd ed., section II.4-II.6
// (their DOPRI5, whose controller constants are the defaults here).
//
// A step is accepted when the RMS over the state of err_i / (atol + rtol max(|y_i|, |y1_i|))
// is at most 1, err the difference of the two embedded solutions. Samples are read from the
// dense output of the step that spans them, so steps need not land on sample times. A step is
// never longer than the sample interval, so that every input feature a record can show is met
// by at least one stage; options.adaptive_max_step replaces that bound (a smooth input sampled
// far faster than the model moves may take longer steps).
//
// Non-smooth elements (a stop's contact, a friction reversal, a reset in AfterStep) are left to
// step control: the error estimate sees the kink and the step shrinks around it; a reset that
// changes the state re-evaluates the first-same-as-last stage. Stiffness is detected as in
// DOPRI5 (h |lambda| estimated from the last two stages above 3.25 for 15 accepted steps) and
// reported in the summary; then, unless options.implicit_when_stiff is false, the run takes
// implicit steps (implicit_step.h) under the same tolerances, and hands back to these once the
// implicit steps find the model soft again (h |lambda| within the boundary for 6 steps). A
// fast mode that is excited rather than damped (a stiff stop ringing in contact) keeps the
// implicit steps short too: when their mean step was not twice the explicit one, the next
// hand-over waits for four times as many stiff steps in a row.
//
// Deterministic: the same model, inputs and options give bit-identical samples. Allocates its
// working arrays once, before the loop.
#ifndef SPRUNG_WORKER_SIM_SOLVER_ADAPTIVE_STEP_H_
#define SPRUNG_WORKER_SIM_SOLVER_ADAPTIVE_STEP_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "worker/sim/solver/model_rhs.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {

// Receives one sample: time t, state y and inputs (u, ud) at t.
using SampleSink =
    std::function<void(double t, const double* y, const double* u, const double* ud)>;

// Where one method hands a run over to another: time t, accepted state y, the next sample to
// write and the step to try first.
struct HandOver {
  double t = 0.0;
  std::vector<double> y;
  std::int64_t next_sample = 1;
  double h = 0.0;  // 0: chosen from the tolerances
};

// Integrates from t = 0 (state rhs.InitialState()) to the last of `samples` sample times
// k / sample_rate and passes every sample, t = 0 included, to `sink` in order. Fills the
// summary's step counts, smallest and largest step, stiffness flag and, on failure, the
// termination and message (a divergence, a step below 1e-14 of the time, or more than
// options.max_steps steps).
SimulationSummary IntegrateAdaptive(ModelRhs& rhs, std::int64_t samples, double sample_rate,
                                    const SolverOptions& options, const SampleSink& sink);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_ADAPTIVE_STEP_H_
