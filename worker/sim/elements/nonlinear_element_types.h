// Registry entries of the nonlinear and hysteretic force elements (smooth_coulomb,
// berg_friction, maxwell, bouc_wen, bump_stop, series_damper_mount). Kept apart from
// element_registry.cc so that the registry only has to call this once.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_NONLINEAR_ELEMENT_TYPES_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_NONLINEAR_ELEMENT_TYPES_H_

#include <vector>

#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {

// Appends the types above, in that order, to `types`.
void AddNonlinearElementTypes(std::vector<ElementType>* types);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_NONLINEAR_ELEMENT_TYPES_H_
