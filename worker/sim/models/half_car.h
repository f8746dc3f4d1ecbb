// The bounce-pitch half car of seed 004: a rigid body (mass m, pitch inertia J) on a front and a
// rear suspension that act directly on the road (no unsprung masses, as in the seed), the rear
// input delayed by the wheelbase. See docs/models.md for the equations and sign conventions.
#ifndef SPRUNG_WORKER_SIM_MODELS_HALF_CAR_H_
#define SPRUNG_WORKER_SIM_MODELS_HALF_CAR_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& HalfCarTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_HALF_CAR_H_
