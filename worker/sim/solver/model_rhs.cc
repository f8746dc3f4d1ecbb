#include "worker/sim/solver/model_rhs.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "absl/strings/str_format.h"

namespace sprung::sim {

ModelRhs::ModelRhs(const DynamicModel& model, std::span<const ChannelDrive> drives)
    : model_(model),
      drives_(drives),
      n_(model.num_dofs()),
      ni_(model.num_inputs()),
      nc_(static_cast<int>(model.connections().size())),
      size_(2 * n_ + model.num_element_states()),
      q_force_(n_),
      deflection_(nc_),
      rate_(nc_),
      force_(nc_),
      dy_(size_),
      outputs_(model.num_outputs()),
      saved_states_(model.num_element_states()) {
  Compact();
  for (const ChannelDrive& d : drives_) {
    rates_jump_ = rates_jump_ || (d.excitation != nullptr && d.excitation->RateJumps());
  }
}

std::vector<double> ModelRhs::InitialState() const {
  std::vector<double> y(size_, 0.0);
  for (int c = 0; c < nc_; ++c) {
    model_.connections()[c].forces.InitialState(y.data() + compact_[c].state);
  }
  return y;
}

void ModelRhs::Inputs(double t, double* u, double* ud) const { Sample(t, false, u, ud); }

void ModelRhs::InputsBefore(double t, double* u, double* ud) const { Sample(t, true, u, ud); }

void ModelRhs::Sample(double t, bool before, double* u, double* ud) const {
  for (int j = 0; j < ni_; ++j) {
    const Excitation* e = drives_[j].excitation;
    if (e == nullptr) {
      u[j] = ud[j] = 0.0;
    } else if (before) {
      e->SampleBefore(t - drives_[j].delay, &u[j], &ud[j]);
    } else {
      e->Sample(t - drives_[j].delay, &u[j], &ud[j]);
    }
  }
}

void ModelRhs::Derivative(const double* y, const double* u, const double* ud, double* dy) {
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

bool ModelRhs::AfterStep(const double* u, const double* ud, double* y) {
  if (!has_element_states()) return false;
  // The hooks see the kinematics at the end of the step.
  Derivative(y, u, ud, dy_.data());
  std::copy(y + 2 * n_, y + size_, saved_states_.begin());
  for (int c = 0; c < nc_; ++c) {
    if (compact_[c].stateful) {
      compact_[c].forces->AfterStep(deflection_[c], rate_[c], y + compact_[c].state);
    }
  }
  return !std::equal(saved_states_.begin(), saved_states_.end(), y + 2 * n_);
}

const std::vector<double>& ModelRhs::Outputs(double t, const double* y, const double* u,
                                             const double* ud) {
  Derivative(y, u, ud, dy_.data());
  Snapshot s;
  s.t = t;
  s.q = y;
  s.qd = y + n_;
  s.qdd = dy_.data() + n_;
  s.u = u;
  s.ud = ud;
  s.deflection = deflection_.data();
  s.rate = rate_.data();
  s.force = force_.data();
  s.states = y + 2 * n_;
  model_.Outputs(s, outputs_.data());
  return outputs_;
}

bool ModelRhs::Diverged(const double* y, double limit, std::string* why) const {
  // A branch-free scan first: it runs after every step, and finds nothing almost always.
  bool fine = true;
  for (int i = 0; i < size_; ++i) fine &= std::isfinite(y[i]);
  for (int i = 0; i < n_; ++i) fine &= std::abs(y[i]) <= limit;
  if (fine) return false;
  for (int i = 0; i < size_; ++i) {
    if (!std::isfinite(y[i])) {
      *why = absl::StrFormat("non-finite state %s", StateName(i));
      return true;
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (std::abs(y[i]) > limit) {
      *why = absl::StrFormat("|%s| = %g exceeds %g", model_.dofs()[i], std::abs(y[i]), limit);
      return true;
    }
  }
  return false;
}

void ModelRhs::Compact() {
  const Eigen::MatrixXd& minv = model_.inverse_mass();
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
      if (minv(i, k) != 0.0) terms_.push_back({k, minv(i, k)});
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

std::string ModelRhs::StateName(int i) const {
  if (i < n_) return "q(" + model_.dofs()[i] + ")";
  if (i < 2 * n_) return "q'(" + model_.dofs()[i - n_] + ")";
  return absl::StrFormat("element state %d", i - 2 * n_);
}

}  // namespace sprung::sim
