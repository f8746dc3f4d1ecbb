// The screening of candidate effects in the identification loop (identify.h): every effect of
// the library is added to the current fit's model and fitted briefly with all its parameters
// free; the best ranked by the share of the residual they explain are refitted in full from
// their best start, and each candidate gets its verdict (acceptance.h). For this folder's
// engine only; thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_SCREENING_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_SCREENING_H_

#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/identify.h"

namespace sprung::coordinator::identification {

// The screening of every candidate of `library` on the current fit, the refits of the best
// ranked and the verdicts; best is the accepted candidate with the lowest BIC (-1: none).
struct Trial {
  std::vector<CandidateScore> scores;  // in library order
  int best = -1;
  std::optional<FitOutcome> best_fit;
  int evaluations = 0;
};

// Screens every effect of `library` on `fit` (whose model holds `applied`) and refits the
// best ranked, within the problem's budget; `index` labels the evaluations with the step the
// candidates would become. A failed screening or refit is a verdict, but CANCELLED and an
// error of the run's observer (`observer`, set by on_evaluated) end the trial with it.
absl::StatusOr<Trial> TryEffects(const IdentificationProblem& problem,
                                 const std::vector<Effect>& library,
                                 const std::vector<Effect>& applied, const FitOutcome& fit,
                                 Evaluator& evaluator, const RunControl& control,
                                 const absl::Status& observer, int index);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_SCREENING_H_
