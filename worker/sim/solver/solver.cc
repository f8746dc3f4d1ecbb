#include "worker/sim/solver/solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "worker/sim/solver/adaptive_step.h"
#include "worker/sim/solver/linear_outputs.h"
#include "worker/sim/solver/linear_step.h"
#include "worker/sim/solver/model_rhs.h"

namespace sprung::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// A fixed-step run (RK4 or exact steps): the state and the inputs at the step's start. Every
// array is sized in the constructor so that the step loop never allocates.
class FixedStepper {
 public:
  explicit FixedStepper(ModelRhs& rhs)
      : rhs_(rhs),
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
  }

  // One RK4 step from t to t + h. The inputs at t + h become those at t of the next step, so
  // each step evaluates the excitations twice (mid and end) instead of four times; where an
  // input's rate jumps at step ends, the last stage takes the left limits and the next step
  // starts from the values after the jump (one more evaluation).
  void Step(double t, double h) {
    const int size = static_cast<int>(y_.size());
    rhs_.Inputs(t + 0.5 * h, um_.data(), udm_.data());
    EndInputs(t + h);
    rhs_.Derivative(y_.data(), u0_.data(), ud0_.data(), k1_.data());
    for (int i = 0; i < size; ++i) tmp_[i] = y_[i] + 0.5 * h * k1_[i];
    rhs_.Derivative(tmp_.data(), um_.data(), udm_.data(), k2_.data());
    for (int i = 0; i < size; ++i) tmp_[i] = y_[i] + 0.5 * h * k2_[i];
    rhs_.Derivative(tmp_.data(), um_.data(), udm_.data(), k3_.data());
    for (int i = 0; i < size; ++i) tmp_[i] = y_[i] + h * k3_[i];
    rhs_.Derivative(tmp_.data(), u1_.data(), ud1_.data(), k4_.data());
    for (int i = 0; i < size; ++i) {
      y_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    }
    NextStart(t + h);
    rhs_.AfterStep(u0_.data(), ud0_.data(), y_.data());
  }

  // One exact step of a linear model from t to t + h (linear_step.h); the inputs at t + h
  // become those at t of the next step, as in Step (so the input's cubic hold between the
  // ends reproduces a series' straight segment exactly).
  void StepExact(double t, double h, LinearStepper& stepper) {
    EndInputs(t + h);
    stepper.Step(u0_.data(), ud0_.data(), u1_.data(), ud1_.data(), y_.data());
    NextStart(t + h);
  }

  const double* y() const { return y_.data(); }
  // The inputs at the current time (after any jump there).
  const double* u() const { return u0_.data(); }
  const double* ud() const { return ud0_.data(); }

 private:
  // The inputs a step ending at t uses there, into u1_ (left limits where rates jump).
  void EndInputs(double t) {
    if (rhs_.rates_jump()) {
      rhs_.InputsBefore(t, u1_.data(), ud1_.data());
    } else {
      rhs_.Inputs(t, u1_.data(), ud1_.data());
    }
  }
  // The next step's start at t: the end inputs, or the values after the jump.
  void NextStart(double t) {
    if (rhs_.rates_jump()) {
      rhs_.Inputs(t, u0_.data(), ud0_.data());
    } else {
      std::swap(u0_, u1_);
      std::swap(ud0_, ud1_);
    }
  }

  ModelRhs& rhs_;
  std::vector<double> y_, tmp_, k1_, k2_, k3_, k4_;
  std::vector<double> u0_, ud0_, um_, udm_, u1_, ud1_;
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
  // What runs when exact steps cannot or should not.
  auto other = [&] {
    return options.method == Method::kAdaptive ? StepPlan{Method::kAdaptive, 0.0} : rk4();
  };
  if (options.method == Method::kAdaptive || !IsLinearModel(model)) return other();
  StepPlan exact{Method::kExact, StepsPerInterval(interval, options.hold_step)};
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
                                 const SolverOptions& options, const SampleSink& sink) {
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
  FixedStepper stepper(rhs);
  std::optional<LinearStepper> exact;
  if (plan.method == Method::kExact) exact.emplace(model, summary.step);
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
        stepper.StepExact(t, h, *exact);
      } else {
        stepper.Step(t, h);
      }
      ++summary.steps;
      if (rhs.Diverged(stepper.y(), options.max_displacement, &why)) {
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
  return summary;
}

}  // namespace

SimulationSummary Simulate(const DynamicModel& model, std::span<const ChannelDrive> drives,
                           double duration, double sample_rate, std::span<const int> outputs,
                           std::vector<std::vector<double>>* records,
                           const SolverOptions& options) {
  using Method = SolverOptions::Method;
  SPRUNG_CHECK(static_cast<int>(drives.size()) == model.num_inputs());
  SPRUNG_CHECK(duration > 0.0 && sample_rate > 0.0);
  records->assign(outputs.size(), {});
  if (options.method == Method::kExact && !IsLinearModel(model)) {
    SimulationSummary summary;
    summary.method = Method::kExact;
    summary.termination = SimulationSummary::Termination::kUnsupported;
    summary.message =
        "the exact method needs a linear model: every element linear and without internal "
        "states";
    return summary;
  }
  const std::int64_t samples = NumSamples(duration, sample_rate);
  const StepPlan plan = PlanSteps(model, duration, sample_rate, options);
  for (std::vector<double>& r : *records) r.reserve(samples);
  ModelRhs rhs(model, drives);
  // Under exact steps the outputs are one matrix product (linear_outputs.h).
  std::optional<LinearOutputs> linear;
  if (plan.method == Method::kExact) linear = LinearOutputs::Probe(rhs, outputs);
  std::vector<double> values(outputs.size());
  auto append = [&](const double* sample, const int* index) {
    for (size_t k = 0; k < outputs.size(); ++k) {
      (*records)[k].push_back(sample[index ? index[k] : k]);
    }
  };
  const SampleSink sink =
      linear ? SampleSink([&](double, const double* y, const double* u, const double* ud) {
        linear->Evaluate(y, u, ud, values.data());
        append(values.data(), nullptr);
      })
             : SampleSink([&](double t, const double* y, const double* u, const double* ud) {
                 append(rhs.Outputs(t, y, u, ud).data(), outputs.data());
               });
  if (plan.method == Method::kAdaptive) {
    return IntegrateAdaptive(rhs, samples, sample_rate, options, sink);
  }
  return IntegrateFixed(rhs, model, samples, sample_rate, plan, options, sink);
}

}  // namespace sprung::sim
