// A scenario's solver settings (SolverSpec, as requests give them) turned into SolverOptions,
// with every field checked.
#ifndef SPRUNG_WORKER_SIM_SOLVER_SOLVER_SETTINGS_H_
#define SPRUNG_WORKER_SIM_SOLVER_SOLVER_SETTINGS_H_

#include <string>

#include "absl/status/statusor.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

// `base` with the settings of `spec` applied: the method by name (MethodName's, or "fixed":
// exact steps for a linear model when they cost less, RK4 otherwise), rtol, atol, max_step and
// min_step when non-zero. Errors are INVALID_ARGUMENT naming `field` + ".method" and so on: an
// unknown method, a tolerance outside (0, 0.1] (rtol) or not positive and finite (atol), a
// negative or non-finite max_step or min_step, a min_step above the RK4 step bound.
absl::StatusOr<SolverOptions> ResolveSolver(const SolverSpec& spec, const SolverOptions& base,
                                            const std::string& field);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_SOLVER_SETTINGS_H_
