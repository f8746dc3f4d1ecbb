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
#include "coordinator/identification/problem.h"

namespace sprung::coordinator::identification {

// Empty when the effect's strength parameters are significant; else why not.
std::string Insignificant(const std::vector<Effect>& library, const std::string& effect,
                          const FitSummary& fit, double min_z);

// Empty when `refit` keeps every constraint at least as well as `current`; else which not.
std::string WorseLimit(const FitSummary& current, const FitSummary& refit);

// Why the refit of candidate `effect` of `library` does not enter the model in place of the
// current fit; empty when it does. The rules, in the order they are checked (the first that
// fails is the verdict): the refit keeps every constraint (WorseLimit); its validation error
// gain `gain` (1 - refit / current) is at least min_validation_gain; its strength parameters
// are significant (Insignificant, min_z); its BIC change `delta_bic` is below -min_bic_drop.
std::string Refusal(const Acceptance& acceptance, const std::vector<Effect>& library,
                    const std::string& effect, const FitSummary& current, const FitSummary& refit,
                    double gain, double delta_bic);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_ACCEPTANCE_H_
