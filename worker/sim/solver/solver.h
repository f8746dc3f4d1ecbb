// The time-domain solver: integrates a DynamicModel driven by its input channels and samples
// chosen outputs at a fixed rate. Three methods:
//  - exact steps (linear_step.h) when every element is linear and memoryless: no truncation
//    error, the input held as a cubic between steps of h <= hold_step; for a piecewise-linear
//    model (stops of exponent 1, dead bands, damper knees: piecewise_step.h) the same between
//    switches located to about 1e-15 of a step;
//  - classic fourth-order Runge-Kutta at a fixed step for every other model: h <= max_step and
//    h <= 2 pi / (steps_per_period * |lambda|max), lambda the eigenvalues of the linearised
//    state matrix [0 I; -M^-1 K, -M^-1 C] and the elements' internal rates;
//  - on request, error-controlled Dormand-Prince 5(4) steps with dense output
//    (adaptive_step.h) under the tolerances rtol and atol, handing over to implicit steps when
//    the model turns stiff;
//  - on request, error-controlled linearly implicit Rosenbrock-W steps (implicit_step.h) for
//    stiff models.
// The fixed-step methods use h = (1 / sample_rate) / m for the smallest integer m that meets
// the bound, so samples land exactly on step boundaries. Deterministic: the same model, inputs
// and options give bit-identical samples.
//
// Start: static equilibrium at zero input (q = q' = 0, element states at their initial value).
// Any non-finite state or |q_i| > max_displacement ends the run as diverged.
//
// Simulate allocates its working arrays once before the loop, never inside it. It is a pure
// function of its arguments and safe to call from several threads at once.
#ifndef SPRUNG_WORKER_SIM_SOLVER_SOLVER_H_
#define SPRUNG_WORKER_SIM_SOLVER_SOLVER_H_

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "worker/sim/excitation/excitation.h"
#include "worker/sim/models/dynamic_model.h"

namespace sprung::sim {

struct SolverOptions {
  enum class Method {
    // kFixedStep, and exact steps with located switches for a piecewise-linear model (which
    // kFixedStep leaves to RK4). Adaptive steps are not the default yet: without event
    // location a Berg friction reset lands on a step end (4e-5 metric error on the top-mount
    // car), and step-control decisions flip between CPUs (docs/models.md, "Solver").
    kAuto,
    kRungeKutta4,  // fixed-step RK4 whatever the model
    kExact,        // exact steps; a model not linear nor piecewise linear ends as kUnsupported
    kAdaptive,     // error-controlled Dormand-Prince 5(4) whatever the model
    kImplicit,     // error-controlled Rosenbrock-W ROS34PW2 (implicit_step.h), for stiff models
    // Exact steps for a linear model when they cost less than RK4, else RK4: results smooth in
    // the model's numbers, as finite-difference fits need (an adaptive step sequence changes
    // with them). Stays so whatever kAuto becomes.
    kFixedStep,
  };
  Method method = Method::kAuto;
  // Tolerances of the adaptive method: a step is accepted when its estimated local error is at
  // most atol + rtol |y| per state (RMS over the state). docs/performance.md ("Error-controlled
  // steps") has each model's metric error against a 1e-12 reference at these and others.
  double rtol = 1e-8;
  double atol = 1e-12;
  // Upper bound on the adaptive and implicit steps (s); 0: the output interval.
  double adaptive_max_step = 0.0;
  // Adaptive: once the model is found stiff (see SimulationSummary::stiff), the rest of the run
  // takes implicit steps (implicit_step.h) under the same tolerances instead of crawling at the
  // explicit method's stability limit.
  bool implicit_when_stiff = true;
  // Upper bound on the exact method's step (s). Its only error is the cubic hold of the input
  // between steps: nil for piecewise-cubic roads whose pieces the steps resolve, O(h^4) for
  // smooth inputs. 2.5e-4 s keeps every metric of the quarter car on class C road at 20 m/s
  // within 1e-7 relative of a 1e-6 s RK4 reference (docs/performance.md, "Accuracy").
  double hold_step = 5e-4;
  // Upper bound on the RK4 step (s). 1e-4 s keeps RK4's error on a 30 Hz input below
  // 1e-8 relative; smaller costs time linearly.
  double max_step = 1e-4;
  // Internal steps per period of the fastest linearised mode. 20 keeps RK4 (stable to
  // h |lambda| < 2.8) far inside its stability region with about 1e-5 amplitude error per
  // period; nonlinear elements that stiffen far beyond their linearisation need more.
  int steps_per_period = 20;
  // |q| beyond this (m or rad) counts as divergence: no vehicle model is valid there.
  double max_displacement = 1.0e3;
  // Refuse runs that would need more internal steps than this (a stiff model with a long
  // duration); they end as kTooManySteps before any work.
  double max_steps = 2.0e9;
  // Refuse RK4 runs whose step, set by the fastest linearised mode, would be shorter than this
  // (s; 0: no floor): kTooManySteps before any work. Fits use it so that a candidate that made
  // a branch absurdly stiff (a 1 us time constant) fails at once instead of crawling.
  double min_step = 0.0;
};

// What drives one input channel: u(t) = excitation(t - delay), or 0 when excitation is null.
// The delay lets one excitation, built for a nominal axle offset, serve a candidate whose
// wheelbase differs.
struct ChannelDrive {
  const Excitation* excitation = nullptr;
  double delay = 0.0;  // s
};

class InputGridCache;  // input_grid.h

struct SimulationSummary {
  enum class Termination { kCompleted, kDiverged, kTooManySteps, kUnsupported };
  Termination termination = Termination::kCompleted;
  SolverOptions::Method method = SolverOptions::Method::kRungeKutta4;  // the one used
  std::string message;        // empty when completed
  double failure_time = 0.0;  // s, when diverged
  double step = 0.0;          // internal step used (s); adaptive: the mean accepted step
  int substeps = 0;           // internal steps per output interval (fixed-step methods)
  std::int64_t steps = 0;     // internal steps taken (adaptive: accepted)
  std::int64_t rejected_steps = 0;  // adaptive: steps tried and refused by error control
  double smallest_step = 0.0;       // adaptive: the shortest accepted step (s)
  // Adaptive: the model turned stiff (h |lambda| beyond the stability boundary for 15
  // accepted steps in a row), so stability rather than accuracy limited the step.
  bool stiff = false;
  std::int64_t implicit_steps = 0;  // accepted implicit steps (kImplicit, or adaptive after stiff)
  std::int64_t switches = 0;  // exact steps of a piecewise-linear model: located break crossings
  bool ok() const { return termination == Termination::kCompleted; }
};

// The method's name as specs write it: "auto", "rk4", "exact", "adaptive", "implicit", "fixed".
std::string_view MethodName(SolverOptions::Method method);

// Number of samples of a record of `duration` s at `sample_rate` Hz: samples at k / sample_rate
// for k = 0 .. n-1 with n = floor(duration * sample_rate) (at least 1).
std::int64_t NumSamples(double duration, double sample_rate);

// The largest RK4 step the solver accepts for `model` under `options` (before fitting it to
// the output interval).
double MaxStableStep(const DynamicModel& model, const SolverOptions& options);

// The method Simulate uses for `model` over `duration` s at `sample_rate` (never kAuto), and
// for the fixed-step methods their internal steps per output interval.
struct StepPlan {
  SolverOptions::Method method = SolverOptions::Method::kRungeKutta4;
  double substeps = 1.0;
};
StepPlan PlanSteps(const DynamicModel& model, double duration, double sample_rate,
                   const SolverOptions& options);

// Simulates `duration` s and records outputs[k] (indices into the model's outputs) into
// (*records)[k], NumSamples(duration, sample_rate) values each (fewer when it diverges).
// REQUIRES: drives.size() == model.num_inputs(), duration > 0, sample_rate > 0, every output
// index valid.
// With `input_cache`, the fixed-step methods read their inputs from a grid shared with the
// other runs that use the cache (input_grid.h); the samples are the same as without.
SimulationSummary Simulate(const DynamicModel& model, std::span<const ChannelDrive> drives,
                           double duration, double sample_rate, std::span<const int> outputs,
                           std::vector<std::vector<double>>* records,
                           const SolverOptions& options = {},
                           InputGridCache* input_cache = nullptr);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_SOLVER_H_
