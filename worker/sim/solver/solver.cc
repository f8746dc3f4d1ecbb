#include "worker/sim/solver/solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "worker/sim/solver/linear_step.h"

namespace sprung::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Working state of one run. Every array is sized in the constructor so that the step loop
// never allocates.
class Integrator {
 public:
  Integrator(const DynamicModel& model, std::span<const ChannelDrive> drives)
      : model_(model),
        drives_(drives),
        n_(model.num_dofs()),
        ni_(model.num_inputs()),
        nc_(static_cast<int>(model.connections().size())),
        size_(2 * n_ + model.num_element_states()),
        minv_(model.inverse_mass()),
        y_(size_, 0.0),
        tmp_(size_),
        k1_(size_),
        k2_(size_),
        k3_(size_),
        k4_(size_),
        q_force_(n_),
        deflection_(nc_),
        rate_(nc_),
        force_(nc_),
        u0_(ni_),
        ud0_(ni_),
        um_(ni_),
        udm_(ni_),
        u1_(ni_),
        ud1_(ni_),
        outputs_(model.num_outputs()) {
    for (int c = 0; c < nc_; ++c) {
      model.connections()[c].forces.InitialState(ElementState(y_.data(), c));
    }
    Compact();
  }

  // The derivative at time t of state y under inputs (u, ud), into dy; leaves the connection
  // kinematics and forces of that evaluation in deflection_, rate_, force_.
  //
  // The sums run over the non-zero coefficients only, in the same order as the dense sums
  // x = sum_i a_ci q_i + sum_j b_cj u_j, Q_i = -sum_c a_ci f_c and qdd = M^-1 Q. That is
  // bit-identical to the dense sums while the state is finite: every accumulator starts at +0,
  // so under round-to-nearest it never becomes -0, and adding the +-0 of a zero coefficient
  // changes nothing. (A non-finite state ends the run as diverged at the same step either way.)
  void Derivative(const double* y, const double* u, const double* ud, double* dy) {
    const double* q = y;
    const double* qd = y + n_;
    std::fill(q_force_.begin(), q_force_.end(), 0.0);
    for (int c = 0; c < nc_; ++c) {
      const CompactConnection& conn = compact_[c];
      double x = 0.0, v = 0.0;
      for (const Term* t = conn.dof_begin; t != conn.dof_end; ++t) {
        x += t->coefficient * q[t->index];
        v += t->coefficient * qd[t->index];
      }
      for (const Term* t = conn.input_begin; t != conn.input_end; ++t) {
        x += t->coefficient * u[t->index];
        v += t->coefficient * ud[t->index];
      }
      const double* s = y + conn.state;
      const double f = conn.forces->Force(x, v, s);
      if (conn.stateful) conn.forces->StateDerivative(x, v, s, dy + conn.state);
      deflection_[c] = x;
      rate_[c] = v;
      force_[c] = f;
      for (const Term* t = conn.dof_begin; t != conn.dof_end; ++t) {
        q_force_[t->index] -= t->coefficient * f;
      }
    }
    for (int i = 0; i < n_; ++i) {
      dy[i] = qd[i];
      double acc = 0.0;
      for (const Term* t = minv_rows_[i]; t != minv_rows_[i + 1]; ++t) {
        acc += t->coefficient * q_force_[t->index];
      }
      dy[n_ + i] = acc;
    }
  }

  void Inputs(double t, double* u, double* ud) const {
    for (int j = 0; j < ni_; ++j) {
      const Excitation* e = drives_[j].excitation;
      if (e != nullptr) {
        e->Sample(t - drives_[j].delay, &u[j], &ud[j]);
      } else {
        u[j] = ud[j] = 0.0;
      }
    }
  }

  void Start() { Inputs(0.0, u0_.data(), ud0_.data()); }

  // One RK4 step from t to t + h. The inputs at t + h become those at t of the next step, so
  // each step evaluates the excitations twice (mid and end) instead of four times.
  void Step(double t, double h) {
    Inputs(t + 0.5 * h, um_.data(), udm_.data());
    Inputs(t + h, u1_.data(), ud1_.data());
    Derivative(y_.data(), u0_.data(), ud0_.data(), k1_.data());
    for (int i = 0; i < size_; ++i) tmp_[i] = y_[i] + 0.5 * h * k1_[i];
    Derivative(tmp_.data(), um_.data(), udm_.data(), k2_.data());
    for (int i = 0; i < size_; ++i) tmp_[i] = y_[i] + 0.5 * h * k2_[i];
    Derivative(tmp_.data(), um_.data(), udm_.data(), k3_.data());
    for (int i = 0; i < size_; ++i) tmp_[i] = y_[i] + h * k3_[i];
    Derivative(tmp_.data(), u1_.data(), ud1_.data(), k4_.data());
    for (int i = 0; i < size_; ++i) {
      y_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    }
    std::swap(u0_, u1_);
    std::swap(ud0_, ud1_);
    if (model_.num_element_states() > 0) AfterStep();
  }

  // One exact step of a linear model from t to t + h (linear_step.h); the inputs at t + h
  // become those at t of the next step, as in Step.
  void StepExact(double t, double h, LinearStepper& stepper) {
    Inputs(t + h, u1_.data(), ud1_.data());
    stepper.Step(u0_.data(), ud0_.data(), u1_.data(), ud1_.data(), y_.data());
    std::swap(u0_, u1_);
    std::swap(ud0_, ud1_);
  }

  // True, with the reason in *why, when the state is non-finite or beyond the limit.
  bool Diverged(double limit, std::string* why) const {
    for (int i = 0; i < size_; ++i) {
      if (!std::isfinite(y_[i])) {
        *why = absl::StrFormat("non-finite state %s", StateName(i));
        return true;
      }
    }
    for (int i = 0; i < n_; ++i) {
      if (std::abs(y_[i]) > limit) {
        *why = absl::StrFormat("|%s| = %g exceeds %g", model_.dofs()[i], std::abs(y_[i]), limit);
        return true;
      }
    }
    return false;
  }

  // Evaluates all outputs at the current state and time t into outputs_.
  const std::vector<double>& Sample(double t) {
    Derivative(y_.data(), u0_.data(), ud0_.data(), k1_.data());
    Snapshot s;
    s.t = t;
    s.q = y_.data();
    s.qd = y_.data() + n_;
    s.qdd = k1_.data() + n_;
    s.u = u0_.data();
    s.ud = ud0_.data();
    s.deflection = deflection_.data();
    s.rate = rate_.data();
    s.force = force_.data();
    s.states = y_.data() + 2 * n_;
    model_.Outputs(s, outputs_.data());
    return outputs_;
  }

 private:
  // One non-zero coefficient of a sum and the index it multiplies.
  struct Term {
    int index;
    double coefficient;
  };
  struct CompactConnection {
    const Connection* forces;
    const Term *dof_begin, *dof_end, *input_begin, *input_end;
    int state;  // offset of the connection's element states in y
    bool stateful;
  };

  // Flattens the model's coefficients into terms_ (non-zero entries only, in index order) so
  // that the step loop reads one contiguous array instead of a vector per connection.
  void Compact() {
    std::vector<std::array<size_t, 4>> ranges(nc_);
    for (int c = 0; c < nc_; ++c) {
      const ModelConnection& conn = model_.connections()[c];
      ranges[c][0] = terms_.size();
      for (int i = 0; i < n_; ++i) {
        if (conn.dof[i] != 0.0) terms_.push_back({i, conn.dof[i]});
      }
      ranges[c][1] = ranges[c][2] = terms_.size();
      for (int j = 0; j < ni_; ++j) {
        if (conn.input[j] != 0.0) terms_.push_back({j, conn.input[j]});
      }
      ranges[c][3] = terms_.size();
    }
    std::vector<size_t> rows(n_ + 1);
    for (int i = 0; i < n_; ++i) {
      rows[i] = terms_.size();
      for (int k = 0; k < n_; ++k) {
        if (minv_(i, k) != 0.0) terms_.push_back({k, minv_(i, k)});
      }
    }
    rows[n_] = terms_.size();
    // terms_ is complete: pointers into it stay valid from here on.
    const Term* base = terms_.data();
    for (int c = 0; c < nc_; ++c) {
      const Connection& forces = model_.connections()[c].forces;
      compact_.push_back({&forces, base + ranges[c][0], base + ranges[c][1], base + ranges[c][2],
                          base + ranges[c][3], 2 * n_ + model_.state_offset(c),
                          forces.StateSize() > 0});
    }
    for (int i = 0; i <= n_; ++i) minv_rows_.push_back(base + rows[i]);
  }

  double* ElementState(double* y, int c) const { return y + 2 * n_ + model_.state_offset(c); }
  const double* ElementState(const double* y, int c) const {
    return y + 2 * n_ + model_.state_offset(c);
  }

  void AfterStep() {
    // The hooks see the kinematics at the end of the step.
    Derivative(y_.data(), u0_.data(), ud0_.data(), k1_.data());
    for (int c = 0; c < nc_; ++c) {
      const Connection& forces = model_.connections()[c].forces;
      if (forces.StateSize() > 0)
        forces.AfterStep(deflection_[c], rate_[c], ElementState(y_.data(), c));
    }
  }

  std::string StateName(int i) const {
    if (i < n_) return "q(" + model_.dofs()[i] + ")";
    if (i < 2 * n_) return "q'(" + model_.dofs()[i - n_] + ")";
    return absl::StrFormat("element state %d", i - 2 * n_);
  }

  const DynamicModel& model_;
  std::span<const ChannelDrive> drives_;
  const int n_, ni_, nc_, size_;
  const Eigen::MatrixXd& minv_;
  std::vector<double> y_, tmp_, k1_, k2_, k3_, k4_;
  std::vector<double> q_force_, deflection_, rate_, force_;
  std::vector<double> u0_, ud0_, um_, udm_, u1_, ud1_;
  std::vector<double> outputs_;
  std::vector<Term> terms_;
  std::vector<CompactConnection> compact_;
  std::vector<const Term*> minv_rows_;
};

}  // namespace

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
  StepPlan rk4{Method::kRungeKutta4, StepsPerInterval(interval, MaxStableStep(model, options))};
  if (options.method == Method::kRungeKutta4 || !IsLinearModel(model)) return rk4;
  StepPlan exact{Method::kExact, StepsPerInterval(interval, options.hold_step)};
  if (options.method == Method::kExact) return exact;
  // RK4 at max_step, not at its stability limit, which depends on the candidate's values.
  const double intervals = static_cast<double>(NumSamples(duration, sample_rate) - 1);
  const double rk4_cost =
      intervals * StepsPerInterval(interval, options.max_step) * RungeKuttaCostPerStep(model);
  const double exact_cost = LinearStepper::SetUpCost(model) +
                            intervals * exact.substeps * LinearStepper::CostPerStep(model);
  return exact_cost < rk4_cost ? exact : rk4;
}

SimulationSummary Simulate(const DynamicModel& model, std::span<const ChannelDrive> drives,
                           double duration, double sample_rate, std::span<const int> outputs,
                           std::vector<std::vector<double>>* records,
                           const SolverOptions& options) {
  using Method = SolverOptions::Method;
  SPRUNG_CHECK(static_cast<int>(drives.size()) == model.num_inputs());
  SPRUNG_CHECK(duration > 0.0 && sample_rate > 0.0);
  SimulationSummary summary;
  records->assign(outputs.size(), {});
  if (options.method == Method::kExact && !IsLinearModel(model)) {
    summary.termination = SimulationSummary::Termination::kUnsupported;
    summary.message =
        "the exact method needs a linear model: every element linear and without internal "
        "states";
    return summary;
  }
  const std::int64_t samples = NumSamples(duration, sample_rate);
  const double interval = 1.0 / sample_rate;
  const StepPlan plan = PlanSteps(model, duration, sample_rate, options);
  summary.method = plan.method;
  summary.substeps = static_cast<int>(std::min(plan.substeps, 2.0e9));
  summary.step = interval / summary.substeps;
  const double total = plan.substeps * static_cast<double>(samples - 1);
  if (total > options.max_steps) {
    summary.termination = SimulationSummary::Termination::kTooManySteps;
    summary.message = absl::StrFormat(
        "the model needs %.3g internal steps of %.3g s (its fastest mode is too fast for the "
        "duration; the limit is %.3g)",
        total, summary.step, options.max_steps);
    return summary;
  }
  for (std::vector<double>& r : *records) r.reserve(samples);

  Integrator integrator(model, drives);
  integrator.Start();
  std::optional<LinearStepper> exact;
  if (plan.method == Method::kExact) exact.emplace(model, summary.step);
  auto record = [&](double t) {
    const std::vector<double>& all = integrator.Sample(t);
    for (size_t k = 0; k < outputs.size(); ++k) (*records)[k].push_back(all[outputs[k]]);
  };
  record(0.0);
  std::string why;
  const double h = summary.step;
  const std::int64_t per_sample = summary.substeps;
  for (std::int64_t k = 1; k < samples; ++k) {
    for (std::int64_t s = 0; s < per_sample; ++s) {
      // Time from the integer step count, so that sample times do not drift.
      const std::int64_t i = (k - 1) * per_sample + s;
      const double t = static_cast<double>(i) * h;
      if (exact) {
        integrator.StepExact(t, h, *exact);
      } else {
        integrator.Step(t, h);
      }
      ++summary.steps;
      if (integrator.Diverged(options.max_displacement, &why)) {
        summary.termination = SimulationSummary::Termination::kDiverged;
        summary.failure_time = static_cast<double>(i + 1) * h;
        summary.message =
            absl::StrFormat("simulation diverged at t = %.6g s: %s", summary.failure_time, why);
        return summary;
      }
    }
    record(static_cast<double>(k) * interval);
  }
  return summary;
}

}  // namespace sprung::sim
