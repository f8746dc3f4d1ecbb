#include "worker/sim/models/dynamic_model.h"

#include <utility>

#include "Eigen/LU"
#include "common/status_macros.h"

namespace sprung::sim {

DynamicModel::DynamicModel(std::vector<std::string> dofs, Eigen::MatrixXd mass,
                           std::vector<InputChannel> inputs,
                           std::vector<ModelConnection> connections, int num_outputs)
    : dofs_(std::move(dofs)),
      mass_(std::move(mass)),
      inputs_(std::move(inputs)),
      connections_(std::move(connections)),
      num_outputs_(num_outputs) {
  SPRUNG_CHECK(mass_.rows() == num_dofs() && mass_.cols() == num_dofs());
  inverse_mass_ = mass_.inverse();
  for (const ModelConnection& c : connections_) {
    SPRUNG_CHECK(static_cast<int>(c.dof.size()) == num_dofs());
    SPRUNG_CHECK(static_cast<int>(c.input.size()) == num_inputs());
    state_offsets_.push_back(num_element_states_);
    num_element_states_ += c.forces.StateSize();
  }
}

Eigen::MatrixXd DynamicModel::Stiffness() const {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(num_dofs(), num_dofs());
  for (const ModelConnection& c : connections_) {
    Eigen::Map<const Eigen::VectorXd> a(c.dof.data(), num_dofs());
    k += c.forces.Linearise().stiffness * a * a.transpose();
  }
  return k;
}

Eigen::MatrixXd DynamicModel::Damping() const {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(num_dofs(), num_dofs());
  for (const ModelConnection& c : connections_) {
    Eigen::Map<const Eigen::VectorXd> a(c.dof.data(), num_dofs());
    d += c.forces.Linearise().damping * a * a.transpose();
  }
  return d;
}

}  // namespace sprung::sim
