#include "coordinator/identification/identify.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/identification/diagnosis.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/elimination.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/loop_state.h"
#include "coordinator/identification/residual_structure.h"
#include "coordinator/identification/resume.h"
#include "coordinator/identification/screening.h"

namespace sprung::coordinator::identification {

int64_t EstimatedEvaluations(const IdentificationProblem& problem) {
  const FitBudget& b = problem.budget;
  // In double, saturated: a spec's budget fields may be anything up to INT32_MAX each.
  const double library = static_cast<double>(
      BuildLibrary(problem.sites, MotionScales{}, problem.sites.damping_parameter).size());
  const double k = static_cast<double>(problem.parameters.size());
  // Levenberg-Marquardt (levenberg_marquardt.cc): the start, per iteration a Jacobian (one
  // point per parameter) and three dampings (one attempt), then the final Jacobian and the
  // fitted point with its series.
  auto fit = [&](double params) { return 2 + params + b.lm_iterations * (params + 3); };
  double total = fit(k);
  if (b.generations > 0) total += static_cast<double>(b.islands) * b.island_size * b.generations + 1;
  // Each effect is added at most once, so the loop has at most `library` steps that add one.
  const int steps = static_cast<int>(std::min<double>(b.max_effects, library));
  for (int s = 1; s <= steps; ++s) {
    const double with = k + 2 * s;  // an effect brings about two parameters
    // Screening: the start and, per iteration, a Jacobian of every parameter and 3 dampings.
    total += (library - (s - 1)) * (1 + b.screen_lm_iterations * (with + 3));
    total += std::min<double>(b.max_refits, library) * fit(with);
    // Multi-start: two searches over the candidate's own box per refit, each with its start
    // and the found point evaluated once more.
    if (b.start_generations > 0) {
      total += std::min<double>(b.max_refits, library) * 2 * (16.0 * b.start_generations + 2);
    }
    // Elimination: at most s (s - 1) / 2 refits without an earlier effect.
    total += 0.5 * s * (s - 1) * fit(with);
  }
  // The force map: Levenberg-Marquardt over at most 63 nodes, 5 iterations, and its response.
  total += 2 + 63 + 5 * (63 + 3) + 1;
  return total >= 9.2e18 ? INT64_MAX : static_cast<int64_t>(total);
}

absl::StatusOr<IdentificationResult> Identify(const IdentificationProblem& problem,
                                              Evaluator& evaluator, const RunControl& outer) {
  SPRUNG_RETURN_IF_ERROR(ValidateProblem(problem));
  // An observer's error (the store refused the evaluations) ends the run even where a failed
  // screening or refit would only be a verdict.
  RunControl control = outer;
  absl::Status observer;
  if (outer.on_evaluated) {
    control.on_evaluated = [&](const EvaluatedBatch& batch) {
      absl::Status s = outer.on_evaluated(batch);
      if (!s.ok() && observer.ok()) observer = s;
      return s;
    };
  }
  LoopState state;
  if (control.resume_from != nullptr) {
    SPRUNG_ASSIGN_OR_RETURN(state, Restore(problem, *control.resume_from, evaluator, control));
  } else {
    SPRUNG_ASSIGN_OR_RETURN(state, FitNominal(problem, evaluator, control));
  }
  IdentificationResult& result = state.result;
  Step& step = state.step;
  FitOutcome& fit = state.fit;
  bool resumed_here = control.resume_from != nullptr;
  for (;;) {
    if (control.cancelled != nullptr && control.cancelled->load()) {
      return absl::CancelledError("identification cancelled");
    }
    if (control.on_resume_point && !resumed_here) control.on_resume_point(Snapshot(state));
    resumed_here = false;
    const int next_index = step.index + 1;
    std::vector<Effect> library;
    if (state.adds < problem.budget.max_effects) {
      for (Effect& e : BuildLibrary(problem.sites, Scales(problem, step.diagnosis, fit.response),
                                    problem.sites.damping_parameter)) {
        const auto has = [&](const std::vector<std::string>& names, const std::string& name) {
          return std::find(names.begin(), names.end(), name) != names.end();
        };
        if (has(result.effects, e.name) || has(state.removed, e.name)) continue;
        if (e.takes_over_damping && has(result.effects, "series_compliance")) continue;
        library.push_back(std::move(e));
      }
    }
    SPRUNG_ASSIGN_OR_RETURN(Trial trial, TryEffects(problem, library, state.applied, fit,
                                                    evaluator, control, observer, next_index));
    step.candidates = std::move(trial.scores);
    step.evaluations += trial.evaluations;
    CompleteStep(control, &state);
    if (trial.best < 0) break;
    // The accepted effect becomes the next step.
    const Effect& added = library[trial.best];
    step = NextStep(next_index, added.name, false, added.description, *trial.best_fit,
                    result.steps.back(), problem);
    result.effects.push_back(added.name);
    state.applied.push_back(added);
    fit = std::move(*trial.best_fit);
    ++state.adds;
    // Backward elimination: an earlier effect the new one made redundant goes.
    for (;;) {
      SPRUNG_ASSIGN_OR_RETURN(Removal removal, TryRemovals(problem, state.applied, fit, evaluator,
                                                           control, observer, step.index + 1));
      step.evaluations += removal.evaluations;
      if (removal.which < 0) break;
      const Effect gone = state.applied[removal.which];
      CompleteStep(control, &state);
      step = NextStep(result.steps.back().index + 1, gone.name, true,
                      absl::StrCat("removed: ", gone.description), *removal.fit,
                      result.steps.back(), problem);
      state.applied.erase(state.applied.begin() + removal.which);
      result.effects.erase(result.effects.begin() + removal.which);
      state.removed.push_back(gone.name);
      fit = std::move(*removal.fit);
    }
  }
  result.final_validation_error = result.steps.back().fit.validation_error;
  SPRUNG_ASSIGN_OR_RETURN(result.structure,
                          AssessRemainingStructure(problem, fit, result.steps.back().diagnosis,
                                                   evaluator, control,
                                                   result.steps.back().index + 1));
  result.evaluations += result.structure.evaluations;
  return std::move(result);
}

}  // namespace sprung::coordinator::identification
