// The right-hand side y' = f(t, y) of a DynamicModel under its input drives, shared by every
// integration method of the solver. The state is y = [q; q'; element states] (size()).
//
// Derivative runs over the non-zero coefficients only, in the same order as the dense sums
// x = sum_i a_ci q_i + sum_j b_cj u_j, Q_i = -sum_c a_ci f_c and qdd = M^-1 Q. That is
// bit-identical to the dense sums while the state is finite: every accumulator starts at +0,
// so under round-to-nearest it never becomes -0, and adding the +-0 of a zero coefficient
// changes nothing.
//
// Owns scratch arrays sized once in the constructor: no call allocates. One instance per run
// (not thread-safe); the model and drives must outlive it.
#ifndef SPRUNG_WORKER_SIM_SOLVER_MODEL_RHS_H_
#define SPRUNG_WORKER_SIM_SOLVER_MODEL_RHS_H_

#include <span>
#include <string>
#include <vector>

#include "worker/sim/models/dynamic_model.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {

class ModelRhs {
 public:
  ModelRhs(const DynamicModel& model, std::span<const ChannelDrive> drives);

  int size() const { return size_; }
  int num_inputs() const { return ni_; }
  std::span<const ChannelDrive> drives() const { return drives_; }
  bool has_element_states() const { return size_ > 2 * n_; }

  // The state at static equilibrium: zeros, element states at their initial value.
  std::vector<double> InitialState() const;

  // The inputs u and their rates ud at time t (num_inputs() values each).
  void Inputs(double t, double* u, double* ud) const;
  // Their left limits at t (Excitation::SampleBefore), for the last stage of a step ending at
  // t; equal to Inputs unless rates_jump().
  void InputsBefore(double t, double* u, double* ud) const;
  // Some input's rate jumps at times the fixed steps land on (Excitation::RateJumps).
  bool rates_jump() const { return rates_jump_; }

  // dy = f(t, y) for inputs (u, ud) at t. Leaves that evaluation's connection kinematics and
  // forces for AfterStep and Outputs.
  void Derivative(const double* y, const double* u, const double* ud, double* dy);

  // The elements' after-step hooks (ForceElement::AfterStep) at the accepted state y, with
  // inputs (u, ud) at its time. Returns true when a hook changed y.
  bool AfterStep(const double* u, const double* ud, double* y);

  // Every model output at time t, state y and inputs (u, ud); valid until the next call.
  const std::vector<double>& Outputs(double t, const double* y, const double* u,
                                     const double* ud);

  // True, with the reason in *why, when y is non-finite or some |q_i| exceeds limit.
  bool Diverged(const double* y, double limit, std::string* why) const;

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
  // that Derivative reads one contiguous array instead of a vector per connection.
  void Compact();
  // Inputs (before = false) or InputsBefore (true).
  void Sample(double t, bool before, double* u, double* ud) const;
  std::string StateName(int i) const;

  const DynamicModel& model_;
  std::span<const ChannelDrive> drives_;
  const int n_, ni_, nc_, size_;
  bool rates_jump_ = false;
  std::vector<double> q_force_, deflection_, rate_, force_, dy_, outputs_, saved_states_;
  std::vector<Term> terms_;
  std::vector<CompactConnection> compact_;
  std::vector<const Term*> minv_rows_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_MODEL_RHS_H_
