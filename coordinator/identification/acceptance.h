// The acceptance rules of the identification loop (identify.h, docs/identification.md): what a
// candidate effect's refit must show to enter the model, and what any refit must keep. The
// thresholds are the problem's Acceptance (problem.h). For this folder's engine only; pure
// functions, thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_ACCEPTANCE_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_ACCEPTANCE_H_

#include <string>
#include <vector>

#include "coordinator/identification/effects.h"
#include "coordinator/identification/identify.h"

namespace sprung::coordinator::identification {

// Empty when the effect's strength parameters are significant; else why not.
std::string Insignificant(const std::vector<Effect>& library, const std::string& effect,
                          const FitSummary& fit, double min_z);

// Empty when `refit` keeps every constraint at least as well as `current`; else which not.
std::string WorseLimit(const FitSummary& current, const FitSummary& refit);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_ACCEPTANCE_H_
