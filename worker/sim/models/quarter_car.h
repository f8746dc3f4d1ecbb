// The quarter car: sprung (body) and unsprung (wheel) masses, a suspension between them and a
// tyre between the wheel and the road. Defaults from seed 004 (a sports car). See
// docs/models.md for the equations and output conventions.
#ifndef SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_H_
#define SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& QuarterCarTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_H_
