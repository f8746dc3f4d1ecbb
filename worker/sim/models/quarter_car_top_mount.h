// The seed-000 quarter vehicle (Kaldas et al.): body and wheel masses, a main spring between
// them, the damper in series with a rubber top mount (series_damper_mount, the massless node an
// internal state) parallel to the spring, and a tyre spring and damper to the road. Reports the
// top-mount deformation (TMD) that seed 000 penalises. See docs/models.md for the equations,
// parameter readings and output conventions.
#ifndef SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_TOP_MOUNT_H_
#define SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_TOP_MOUNT_H_

#include "worker/sim/models/topology.h"

namespace sprung::sim {

const DynamicTopology& QuarterCarTopMountTopology();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_QUARTER_CAR_TOP_MOUNT_H_
