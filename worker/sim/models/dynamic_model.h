// A dynamic model instance: the mechanical system of one candidate, ready for the solver and
// for modal analysis. Degrees of freedom q (m or rad) with a constant mass matrix M; input
// channels u (imposed displacements, e.g. the road under an axle); connections whose deflection
// is linear in q and u,
//
//     x_c = sum_i a_ci q_i + sum_j b_cj u_j,      v_c = the same with q', u',
//
// each carrying force elements whose force F_c (tension positive) acts on the DOFs as the
// generalised force Q_i = -sum_c a_ci F_c, so that  M q'' = Q. Deflections are measured from the
// static ride position (gravity and spring preload balance there), so the zero state is the
// static equilibrium at zero input.
//
// Built per candidate by a DynamicTopology; immutable afterwards; safe for concurrent const use
// (the solver keeps all mutable state itself).
#ifndef SPRUNG_WORKER_SIM_MODELS_DYNAMIC_MODEL_H_
#define SPRUNG_WORKER_SIM_MODELS_DYNAMIC_MODEL_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "worker/sim/elements/connection.h"

namespace sprung::sim {

struct InputChannel {
  std::string name;
  double axle_offset = 0.0;  // m behind the front axle; delays road inputs by offset / speed
  // Whether the scenario's common excitation (a road profile) drives this channel. Lateral and
  // longitudinal frame inputs do not: they move only with their own per-channel excitation.
  bool takes_common_excitation = true;
  // The wheel track an iso8608 common excitation gives this channel: the right track is the
  // left one's coherent partner (worker/sim/excitation/iso8608.cc, parameter "track").
  bool right_track = false;
};

struct ModelConnection {
  Connection forces;
  std::vector<double> dof;    // a_c, one per DOF
  std::vector<double> input;  // b_c, one per input channel
};

// The motion at one instant, as outputs see it. Arrays are indexed by DOF, input channel or
// connection; all point into solver-owned storage valid only during the call.
struct Snapshot {
  double t = 0.0;
  const double* q = nullptr;
  const double* qd = nullptr;
  const double* qdd = nullptr;
  const double* u = nullptr;
  const double* ud = nullptr;
  const double* deflection = nullptr;
  const double* rate = nullptr;
  const double* force = nullptr;
  // The element-state block (connection c's slice starts at DynamicModel::state_offset(c)), for
  // models that report an element's internal quantity (the top-mount deformation). May be
  // nullptr when the model has no element states.
  const double* states = nullptr;
};

class DynamicModel {
 public:
  // REQUIRES: mass is square, symmetric positive definite, of size dofs.size(); every
  // connection's dof/input vectors have dofs.size() / inputs.size() entries.
  DynamicModel(std::vector<std::string> dofs, Eigen::MatrixXd mass,
               std::vector<InputChannel> inputs, std::vector<ModelConnection> connections,
               int num_outputs);
  virtual ~DynamicModel() = default;

  int num_dofs() const { return static_cast<int>(dofs_.size()); }
  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return num_outputs_; }
  // Internal states of all elements of all connections.
  int num_element_states() const { return num_element_states_; }

  const std::vector<std::string>& dofs() const { return dofs_; }
  const Eigen::MatrixXd& mass() const { return mass_; }
  const Eigen::MatrixXd& inverse_mass() const { return inverse_mass_; }
  const std::vector<InputChannel>& inputs() const { return inputs_; }
  const std::vector<ModelConnection>& connections() const { return connections_; }
  // Offset of connection c's states within the element-state block.
  int state_offset(int c) const { return state_offsets_[c]; }

  // Linearised stiffness and damping matrices K = sum_c a_c a_c^T k_c, C likewise.
  Eigen::MatrixXd Stiffness() const;
  Eigen::MatrixXd Damping() const;

  // Writes num_outputs() values, in the order of the topology's ModelInfo::outputs.
  virtual void Outputs(const Snapshot& s, double* out) const = 0;

 private:
  std::vector<std::string> dofs_;
  Eigen::MatrixXd mass_;
  Eigen::MatrixXd inverse_mass_;
  std::vector<InputChannel> inputs_;
  std::vector<ModelConnection> connections_;
  std::vector<int> state_offsets_;
  int num_element_states_ = 0;
  int num_outputs_ = 0;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_DYNAMIC_MODEL_H_
