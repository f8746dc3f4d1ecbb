// A dynamic topology written in the request (ModelDefinition, worker/sim/model_definition.h)
// instead of compiled into the worker. It checks the definition once and builds one
// DynamicModel per candidate, like the compiled topologies.
//
// Kinematics. Each body's DOFs are motions of its centre of gravity in the fixed axes
// (ISO 8855: x forward, y left, z up): translations x, y, z (m) and small rotations roll, pitch,
// yaw (rad) about x, y, z, right-handed, so positive pitch lowers the front. A point r =
// (x, y, z) from the centre of gravity moves by
//     dx = X + z pitch - y yaw,   dy = Y + x yaw - z roll,   dz = Z + y roll - x pitch,
// keeping only the DOFs the body has. A connection's deflection is the motion of `from` minus
// that of `to` along its direction (an input: minus the input's displacement), so it is linear
// in q and u as DynamicModel requires. The mass matrix is diagonal: the mass on each
// translation, the principal moments of inertia on the rotations.
//
// DOFs are named "<body>.<dof>" ("body.pitch"), or by the body's name alone when the body has
// one DOF ("wheel_fl").
//
// Parameters, in this order: the declared ones, then "<body>.mass" / ".ixx" / ".iyy" / ".izz"
// for each of those given as a plain number. Any other number that is a plain number is a
// constant of the model. Element roles given as numbers are addressed as "<element>.<role>"
// like elements a request adds; roles naming a declared parameter read it.
//
// Checks (INVALID_ARGUMENT naming the field under "model.definition."): names (non-empty,
// letters, digits and '_', unique among bodies, points and inputs, and among connections,
// elements and outputs), a missing or non-positive mass or needed inertia (at the default values
// and per candidate), unknown DOF, point, body, input, connection, element type or role, a
// connection to nothing or to itself, a DOF or combination of DOFs that no connection restrains
// (a free mechanism, judged from the connections' geometry at the default values), outputs
// with no or several sources or an unknown quantity or direction, and the size limits below.
//
// Immutable after MakeDefinedTopology; thread-safe.
#ifndef SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_H_
#define SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "worker/sim/model_definition.h"
#include "worker/sim/models/topology.h"

namespace sprung::sim {

// Size limits of one definition (docs/models.md). The solver's dense M^-1 and connection rows
// cost O(dofs^2) per step, which these keep within a worker's reach.
struct DefinitionLimits {
  static constexpr int kMaxDofs = 1000;
  static constexpr int kMaxBodies = 1000;
  static constexpr int kMaxPoints = 10000;
  static constexpr int kMaxInputs = 1000;
  static constexpr int kMaxConnections = 10000;
  static constexpr int kMaxOutputs = 10000;
  static constexpr int kMaxParameters = 10000;
};

absl::StatusOr<std::unique_ptr<DynamicTopology>> MakeDefinedTopology(
    const ModelDefinition& definition);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_H_
