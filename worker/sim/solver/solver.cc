#include "worker/sim/solver/solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "worker/sim/solver/adaptive_step.h"
#include "worker/sim/solver/implicit_step.h"
#include "worker/sim/solver/input_grid.h"
#include "worker/sim/solver/linear_outputs.h"
#include "worker/sim/solver/linear_step.h"
#include "worker/sim/solver/model_rhs.h"
#include "worker/sim/solver/piecewise_step.h"

namespace sprung::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// A fixed-step run (RK4 or exact steps): the state and the inputs at the step's start. Every
// array is sized in the constructor so that the step loop never allocates. With a grid the
// inputs are read from it (input_grid.h), else sampled here; the values are the same.
class FixedStepper {
 public:
  FixedStepper(ModelRhs& rhs, const InputGrid* grid)
      : rhs_(rhs),
        grid_(grid),
        y_(rhs.InitialState()),
        tmp_(y_.size()),
        k1_(y_.size()),
        k2_(y_.size()),
        k3_(y_.size()),
        k4_(y_.size()),
        u0_(rhs.num_inputs()),
        ud0_(rhs.num_inputs()),
        um_(rhs.num_inputs()),
        udm_(rhs.num_inputs()),
        u1_(rhs.num_inputs()),
        ud1_(rhs.num_inputs()) {
    rhs_.Inputs(0.0, u0_.data(), ud0_.data());
    start_u_ = u0_.data();
    start_ud_ = ud0_.data();
  }

  // RK4 step i from t = i h to t + h. The inputs at t + h become those at t of the next step,
  // so each step evaluates the excitations twice (mid and end) instead of four times; where an
  // input's rate jumps at step ends, the last stage takes the left limits and the next step
  // starts from the values after the jump (one more evaluation).
  void Step(std::int64_t i, double t, double h) {
    const int size = static_cast<int>(y_.size());
    const double *um = um_.data(), *udm = udm_.data();
    if (grid_ != nullptr) {
      um = grid_->mid_u(i);
      udm = grid_->mid_ud(i);
    } else {
      rhs_.Inputs(t + 0.5 * h, um_.data(), udm_.data());
    }
    const End end = EndInputs(i, t + h);
    rhs_.Derivative(y_.data(), start_u_, start_ud_, k1_.data());
    for (int k = 0; k < size; ++k) tmp_[k] = y_[k] + 0.5 * h * k1_[k];
    rhs_.Derivative(tmp_.data(), um, udm, k2_.data());
    for (int k = 0; k < size; ++k) tmp_[k] = y_[k] + 0.5 * h * k2_[k];
    rhs_.Derivative(tmp_.data(), um, udm, k3_.data());
    for (int k = 0; k < size; ++k) tmp_[k] = y_[k] + h * k3_[k];
    rhs_.Derivative(tmp_.data(), end.u, end.ud, k4_.data());
    for (int k = 0; k < size; ++k) {
      y_[k] += h / 6.0 * (k1_[k] + 2.0 * k2_[k] + 2.0 * k3_[k] + k4_[k]);
    }
    NextStart(i, t + h);
    rhs_.AfterStep(start_u_, start_ud_, y_.data());
  }

  // Exact step i of a linear model from t to t + h (linear_step.h); the inputs at t + h
  // become those at t of the next step, as in Step (so the input's cubic hold between the
  // ends reproduces a series' straight segment exactly).
  void StepExact(std::int64_t i, double t, double h, LinearStepper& stepper) {
    const End end = EndInputs(i, t + h);
    stepper.Step(start_u_, start_ud_, end.u, end.ud, y_.data());
    NextStart(i, t + h);
  }

  // The same for a piecewise-linear model (piecewise_step.h); false, with *why, when the step
  // could not be completed.
  bool StepPiecewise(std::int64_t i, double t, double h, PiecewiseStepper& stepper,
                     std::string* why) {
    const End end = EndInputs(i, t + h);
    if (!stepper.Step(start_u_, start_ud_, end.u, end.ud, y_.data(), why)) return false;
    NextStart(i, t + h);
    return true;
  }

  const double* y() const { return y_.data(); }
  // The inputs at the current time (after any jump there).
  const double* u() const { return start_u_; }
  const double* ud() const { return start_ud_; }

 private:
  struct End {
    const double *u, *ud;
  };
  // The inputs step i, ending at t, uses there (left limits where rates jump).
  End EndInputs(std::int64_t i, double t) {
    if (grid_ != nullptr) return {grid_->end_u(i), grid_->end_ud(i)};
    if (rhs_.rates_jump()) {
      rhs_.InputsBefore(t, u1_.data(), ud1_.data());
    } else {
      rhs_.Inputs(t, u1_.data(), ud1_.data());
    }
    return {u1_.data(), ud1_.data()};
  }
  // The next step's start at t: the end inputs, or the values after the jump.
  void NextStart(std::int64_t i, double t) {
    if (grid_ != nullptr) {
      start_u_ = grid_->next_u(i);
      start_ud_ = grid_->next_ud(i);
      return;
    }
    if (rhs_.rates_jump()) {
      rhs_.Inputs(t, u0_.data(), ud0_.data());
    } else {
      std::swap(u0_, u1_);
      std::swap(ud0_, ud1_);
    }
    start_u_ = u0_.data();
    start_ud_ = ud0_.data();
  }

  ModelRhs& rhs_;
  const InputGrid* grid_;
  std::vector<double> y_, tmp_, k1_, k2_, k3_, k4_;
  std::vector<double> u0_, ud0_, um_, udm_, u1_, ud1_;
  const double *start_u_, *start_ud_;  // the inputs at the current step's start
};

}  // namespace

std::string_view MethodName(SolverOptions::Method method) {
  switch (method) {
    case SolverOptions::Method::kAuto:
      return "auto";
    case SolverOptions::Method::kRungeKutta4:
      return "rk4";
    case SolverOptions::Method::kExact:
      return "exact";
    case SolverOptions::Method::kAdaptive:
      return "adaptive";
    case SolverOptions::Method::kImplicit:
      return "implicit";
    case SolverOptions::Method::kFixedStep:
      return "fixed";
  }
  return "?";
}

std::int64_t NumSamples(double duration, double sample_rate) {
  // The relative nudge keeps 0.3 s * 10 Hz at 3 samples despite binary rounding.
  const double n = std::floor(duration * sample_rate * (1.0 + 1e-12));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

double MaxStableStep(const DynamicModel& model, const SolverOptions& options) {
  const int n = model.num_dofs();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -model.inverse_mass() * model.Stiffness();
  a.bottomRightCorner(n, n) = -model.inverse_mass() * model.Damping();
  double rate = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().cwiseAbs().maxCoeff();
  for (const ModelConnection& c : model.connections()) {
    rate = std::max(rate, c.forces.InternalRate());
  }
  double step = options.max_step;
  if (rate > 0.0 && std::isfinite(rate)) {
    step = std::min(step, kTwoPi / (options.steps_per_period * rate));
  }
  return step;
}

namespace {

// Smallest m with interval / m <= step (at least 1).
double StepsPerInterval(double interval, double step) {
  return std::max(1.0, std::ceil(interval / step * (1.0 - 1e-12)));
}

// Multiply-adds of one RK4 step: four derivatives, each the connections' kinematics and forces
// (about two per coefficient and a few per force) and the product with M^-1, over the non-zero
// coefficients as the step loop runs them. (A coefficient is zero by the model's structure, a
// body a connection does not reach, or in the rare case of a geometric value exactly zero.)
double RungeKuttaCostPerStep(const DynamicModel& model) {
  double terms = 0.0;
  for (const ModelConnection& c : model.connections()) {
    for (double a : c.dof) terms += a != 0.0 ? 3.0 : 0.0;
    for (double b : c.input) terms += b != 0.0 ? 2.0 : 0.0;
    terms += 4.0;
  }
  terms += static_cast<double>((model.inverse_mass().array() != 0.0).count());
  return 4.0 * (terms + 2.0 * model.num_dofs());
}

}  // namespace

StepPlan PlanSteps(const DynamicModel& model, double duration, double sample_rate,
                   const SolverOptions& options) {
  using Method = SolverOptions::Method;
  const double interval = 1.0 / sample_rate;
  // RK4's step needs the linearised modes: found only when RK4 may run.
  auto rk4 = [&] {
    return StepPlan{Method::kRungeKutta4,
                    StepsPerInterval(interval, MaxStableStep(model, options))};
  };
  if (options.method == Method::kRungeKutta4) return rk4();
  if (options.method == Method::kImplicit) return StepPlan{Method::kImplicit, 0.0};
  // What runs when exact steps cannot or should not.
  auto other = [&] {
    return options.method == Method::kAdaptive ? StepPlan{Method::kAdaptive, 0.0} : rk4();
  };
  if (options.method == Method::kAdaptive) return other();
  StepPlan exact{Method::kExact, StepsPerInterval(interval, options.hold_step)};
  // A piecewise-linear model is stepped exactly between located switches: no truncation error
  // at any stiffness of its pieces, where RK4 pays for the stiffest piece throughout. Not under
  // kFixedStep: a fit that moves a stop's exponent off 1 would change method inside one finite
  // difference.
  if (!IsLinearModel(model)) {
    const bool piecewise =
        options.method != Method::kFixedStep && IsPiecewiseLinearModel(model);
    return piecewise ? exact : other();
  }
  if (options.method == Method::kExact) return exact;
  // Against RK4 at max_step, a bound on what the adaptive method costs on a linear model
  // whose fastest mode it must resolve (its steps depend on the candidate's values).
  const double intervals = static_cast<double>(NumSamples(duration, sample_rate) - 1);
  const double rk4_cost =
      intervals * StepsPerInterval(interval, options.max_step) * RungeKuttaCostPerStep(model);
  const double exact_cost = LinearStepper::SetUpCost(model) +
                            intervals * exact.substeps * LinearStepper::CostPerStep(model);
  return exact_cost < rk4_cost ? exact : other();
}

namespace {

// The fixed-step loop of RK4 or exact steps; samples land on step boundaries.
SimulationSummary IntegrateFixed(ModelRhs& rhs, const DynamicModel& model, std::int64_t samples,
                                 double sample_rate, const StepPlan& plan,
                                 const SolverOptions& options, InputGridCache* input_cache,
                                 const SampleSink& sink) {
  using Method = SolverOptions::Method;
  SimulationSummary summary;
  summary.method = plan.method;
  const double interval = 1.0 / sample_rate;
  summary.substeps = static_cast<int>(std::min(plan.substeps, 2.0e9));
  summary.step = interval / summary.substeps;
  const double total = plan.substeps * static_cast<double>(samples - 1);
  if (plan.method == Method::kRungeKutta4 && summary.step < options.min_step * (1.0 - 1e-12)) {
    summary.termination = SimulationSummary::Termination::kTooManySteps;
    summary.message = absl::StrFormat(
        "the model needs RK4 steps of %.3g s (its fastest mode is too fast), below "
        "solver.min_step %.3g s",
        summary.step, options.min_step);
    return summary;
  }
  if (total > options.max_steps) {
    summary.termination = SimulationSummary::Termination::kTooManySteps;
    summary.message = absl::StrFormat(
        "the model needs %.3g internal steps of %.3g s (its fastest mode is too fast for the "
        "duration; the limit is %.3g)",
        total, summary.step, options.max_steps);
    return summary;
  }
  std::shared_ptr<const InputGrid> grid;
  if (input_cache != nullptr && rhs.num_inputs() > 0) {
    grid = input_cache->Get(rhs, summary.step, summary.substeps * (samples - 1),
                            plan.method == Method::kRungeKutta4);
  }
  FixedStepper stepper(rhs, grid.get());
  std::optional<LinearStepper> exact;
  std::optional<PiecewiseStepper> piecewise;
  if (plan.method == Method::kExact) {
    if (IsLinearModel(model)) {
      exact.emplace(model, summary.step);
    } else {
      piecewise.emplace(model, summary.step);
    }
  }
  sink(0.0, stepper.y(), stepper.u(), stepper.ud());
  std::string why;
  const double h = summary.step;
  const std::int64_t per_sample = summary.substeps;
  for (std::int64_t k = 1; k < samples; ++k) {
    for (std::int64_t s = 0; s < per_sample; ++s) {
      // Time from the integer step count, so that sample times do not drift.
      const std::int64_t i = (k - 1) * per_sample + s;
      const double t = static_cast<double>(i) * h;
      if (exact) {
        stepper.StepExact(i, t, h, *exact);
      } else if (piecewise) {
        if (!stepper.StepPiecewise(i, t, h, *piecewise, &why)) {
          summary.termination = SimulationSummary::Termination::kTooManySteps;
          summary.failure_time = t;
          summary.message = absl::StrFormat("at t = %.6g s: %s", t, why);
          summary.switches = piecewise->switches();
          return summary;
        }
      } else {
        stepper.Step(i, t, h);
      }
      ++summary.steps;
      // Exact steps are checked once per sample: a non-finite state stays so, and the steps
      // are cheap enough for the check to cost a fifth of them.
      if ((plan.method != Method::kExact || s + 1 == per_sample) &&
          rhs.Diverged(stepper.y(), options.max_displacement, &why)) {
        summary.termination = SimulationSummary::Termination::kDiverged;
        summary.failure_time = static_cast<double>(i + 1) * h;
        summary.message =
            absl::StrFormat("simulation diverged at t = %.6g s: %s", summary.failure_time, why);
        return summary;
      }
    }
    const double t = static_cast<double>(k) * interval;
    sink(t, stepper.y(), stepper.u(), stepper.ud());
  }
  if (piecewise) summary.switches = piecewise->switches();
  return summary;
}

}  // namespace

SimulationSummary Simulate(const DynamicModel& model, std::span<const ChannelDrive> drives,
                           double duration, double sample_rate, std::span<const int> outputs,
                           std::vector<std::vector<double>>* records,
                           const SolverOptions& options, InputGridCache* input_cache) {
  using Method = SolverOptions::Method;
  SPRUNG_CHECK(static_cast<int>(drives.size()) == model.num_inputs());
  SPRUNG_CHECK(duration > 0.0 && sample_rate > 0.0);
  records->assign(outputs.size(), {});
  if (options.method == Method::kExact && !IsLinearModel(model) &&
      !IsPiecewiseLinearModel(model)) {
    SimulationSummary summary;
    summary.method = Method::kExact;
    summary.termination = SimulationSummary::Termination::kUnsupported;
    summary.message =
        "the exact method needs a linear or piecewise-linear model: every element linear, or "
        "affine between breaks (a stop of exponent 1, a dead band, a damper knee), and without "
        "internal states";
    return summary;
  }
  const std::int64_t samples = NumSamples(duration, sample_rate);
  const StepPlan plan = PlanSteps(model, duration, sample_rate, options);
  for (std::vector<double>& r : *records) r.reserve(samples);
  ModelRhs rhs(model, drives);
  // Under exact steps the outputs are one matrix product (linear_outputs.h) per block of
  // samples, whose [z; u; u'] the sink collects.
  std::optional<LinearOutputs> linear;
  if (plan.method == Method::kExact && IsLinearModel(model)) {
    linear = LinearOutputs::Probe(rhs, outputs);
  }
  constexpr std::int64_t kBlock = 1024;
  std::vector<double> block;
  std::int64_t in_block = 0;
  auto flush = [&] {
    if (in_block > 0) linear->AppendBlock(block.data(), kBlock, in_block, records);
    in_block = 0;
  };
  auto append = [&](const std::vector<double>& all) {
    for (size_t k = 0; k < outputs.size(); ++k) (*records)[k].push_back(all[outputs[k]]);
  };
  const int states = rhs.size(), ni = rhs.num_inputs();
  SampleSink sink;
  if (linear) {
    block.resize(static_cast<size_t>(kBlock) * linear->columns());
    sink = [&](double, const double* y, const double* u, const double* ud) {
      // Column by column: entry j of the block's sample i at j * kBlock + i.
      double* w = block.data() + in_block;
      for (int j = 0; j < states; ++j) w[j * kBlock] = y[j];
      for (int j = 0; j < ni; ++j) {
        w[(states + j) * kBlock] = u[j];
        w[(states + ni + j) * kBlock] = ud[j];
      }
      if (++in_block == kBlock) flush();
    };
  } else {
    sink = [&](double t, const double* y, const double* u, const double* ud) {
      append(rhs.Outputs(t, y, u, ud));
    };
  }
  SimulationSummary summary;
  if (plan.method == Method::kAdaptive) {
    summary = IntegrateAdaptive(rhs, samples, sample_rate, options, sink);
  } else if (plan.method == Method::kImplicit) {
    summary = IntegrateImplicit(rhs, samples, sample_rate, options, sink);
  } else {
    summary = IntegrateFixed(rhs, model, samples, sample_rate, plan, options, input_cache, sink);
  }
  if (linear) flush();
  return summary;
}
}  // namespace sprung::sim
