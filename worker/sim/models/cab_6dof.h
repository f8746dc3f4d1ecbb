// The 6-DOF cab of seed 002: a rigid commercial-vehicle cab (x, y, z, roll, pitch, yaw) on four
// air spring-damper units (vertical) and translational bushings (lateral, longitudinal) at the
// mounts, driven by seven frame channels: four vertical, two lateral, one longitudinal. Mass,
// inertia and geometry are chosen so the linearised modes land near the seed's (roll 0.973 Hz,
// pitch 1.316 Hz, vertical 2.181 Hz, lateral 7.827 Hz). See docs/models.md ("cab_6dof").
#ifndef SPRUNG_WORKER_SIM_MODELS_CAB_6DOF_H_
#define SPRUNG_WORKER_SIM_MODELS_CAB_6DOF_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& Cab6DofTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_CAB_6DOF_H_
