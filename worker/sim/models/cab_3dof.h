// The 3-DOF cab of seed 001 (Zhao et al.): bounce, pitch and roll of a rigid truck cab on four
// mounts (linear spring and damper in parallel by default), each driven by the frame's vertical
// motion under it. See docs/models.md ("cab_3dof") for the equations, signs and the geometry
// chosen where the seed's values were lost.
#ifndef SPRUNG_WORKER_SIM_MODELS_CAB_3DOF_H_
#define SPRUNG_WORKER_SIM_MODELS_CAB_3DOF_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& Cab3DofTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_CAB_3DOF_H_
