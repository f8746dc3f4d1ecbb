// Backward elimination for the identification loop, so that an effect accepted early as an
// imitation of one found later does not stay in the model: after an effect is accepted, the
// model is refitted without each earlier one; an earlier effect that no longer earns its place
// goes (identify.h's loop reports the removal as a step of its own).
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_ELIMINATION_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_ELIMINATION_H_

#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/fit.h"

namespace sprung::coordinator::identification {

// An earlier effect elimination takes out: which (-1: none) and the fit without it.
struct Removal {
  int which = -1;
  std::optional<FitOutcome> fit;
  int evaluations = 0;
};

// Refits the model without each effect but the newest; an effect goes when its removal raises
// the BIC by less than min_bic_drop and the validation error by less than min_validation_gain
// (it no longer earns its entry) and keeps every constraint. Of those, the lowest BIC goes.
absl::StatusOr<Removal> TryRemovals(const IdentificationProblem& problem,
                                    const std::vector<Effect>& applied, const FitOutcome& fit,
                                    Evaluator& evaluator, const RunControl& control,
                                    const absl::Status& observer, int index);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_ELIMINATION_H_
