// A component test rig: a measured displacement is imposed across one element assembly and the
// force it transmits is the output (a damper on a servo-hydraulic actuator, a mount on a
// shaker). Two connections see the same deflection x = displacement input:
//
//     F = f0 + F_assembly(x, v) + u_command * F_scaled(x, v)
//
// "assembly" carries the passive elements (defaults: linear spring k and damper c);
// "scaled" carries elements whose force is multiplied by the measured "command" channel (a
// semi-active damper's control voltage: its elements' coefficients are per unit of command).
// f0 is the rig's force offset (load-cell zero, gas preload). See docs/models.md.
#ifndef SPRUNG_WORKER_SIM_MODELS_COMPONENT_RIG_H_
#define SPRUNG_WORKER_SIM_MODELS_COMPONENT_RIG_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& ComponentTestTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_COMPONENT_RIG_H_
