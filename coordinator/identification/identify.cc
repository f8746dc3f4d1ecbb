#include "coordinator/identification/identify.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "coordinator/identification/acceptance.h"
#include "coordinator/identification/diagnosis.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/elimination.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/levenberg_marquardt.h"
#include "coordinator/identification/residual_structure.h"
#include "coordinator/identification/resume.h"
#include "coordinator/identification/screening.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {
namespace {

// The fitted point of a step: its parameter values in the model's parameter order.
Eigen::VectorXd FittedPoint(const Step& step) {
  Eigen::VectorXd x(static_cast<int>(step.fit.parameters.size()));
  for (std::size_t i = 0; i < step.fit.parameters.size(); ++i) {
    x[static_cast<int>(i)] = step.fit.parameters[i].value;
  }
  return x;
}

// The step a fit makes after `prev`: its figures, how the parameters both share moved, and a
// warning for each parameter of the problem's own that moved more than max_base_move.
Step NextStep(int index, const std::string& effect, bool removed, const std::string& description,
              const FitOutcome& fit, const Step& prev, const IdentificationProblem& problem) {
  Step next;
  next.index = index;
  next.effect = effect;
  next.removed = removed;
  next.description = description;
  next.fit = fit.summary;
  next.model = fit.sim->model().model;
  next.delta_bic = fit.summary.bic - prev.fit.bic;
  for (const ParameterEstimate& before : prev.fit.parameters) {
    for (const ParameterEstimate& now : next.fit.parameters) {
      if (now.name != before.name) continue;
      const double change = before.value != 0.0 ? now.value / before.value - 1.0 : 0.0;
      next.moved.push_back({now.name, change});
      const bool declared = std::any_of(problem.parameters.begin(), problem.parameters.end(),
                                        [&](const FitParameter& p) { return p.name == now.name; });
      if (declared && std::abs(change) > problem.acceptance.max_base_move) {
        const std::string why =
            removed ? absl::StrCat(now.name, " takes back what the effect carried")
                    : absl::StrCat("the effect takes over what ", now.name,
                                   " carried, or imitates another missing effect");
        next.fit.warnings.push_back(absl::StrFormat(
            "%s moved %+.1f %% (more than %.0f %%) with %s %s: %s", now.name, 100 * change,
            100 * problem.acceptance.max_base_move, effect, removed ? "removed" : "added", why));
      }
    }
  }
  next.diagnosis = Diagnose(*fit.sim, fit.response);
  return next;
}

// The loop's state between steps: what a resume point holds, with the series.
struct LoopState {
  IdentificationResult result;              // completed steps, accepted effects
  std::vector<ModelUnderTest> step_models;  // of result.steps
  Step step;                                // fitted; its screening comes next
  FitOutcome fit;                           // step's fit
  std::vector<Effect> applied;              // result.effects' definitions, in order
  std::vector<std::string> removed;         // taken out by elimination: never tried again
  int adds = 0;
};

// The fit of the problem's own model: step 0.
absl::StatusOr<LoopState> FitNominal(const IdentificationProblem& problem, Evaluator& evaluator,
                                     const RunControl& control) {
  LoopState s;
  s.result.name = problem.name;
  ModelUnderTest nominal{problem.model, problem.parameters};
  SPRUNG_ASSIGN_OR_RETURN(s.fit, FitAll(problem, nominal, StartValues(nominal), true,
                                        problem.budget.lm_iterations, evaluator, control, 0,
                                        "nominal"));
  s.step.description = "nominal model";
  s.step.fit = s.fit.summary;
  s.step.model = s.fit.sim->model().model;
  s.step.diagnosis = Diagnose(*s.fit.sim, s.fit.response);
  s.step.evaluations = s.fit.evaluations;
  s.result.initial_validation_error = s.fit.summary.validation_error;
  return s;
}

// The current step is complete: it goes into the result and to the observer.
void CompleteStep(const RunControl& control, LoopState* s) {
  s->result.evaluations += s->step.evaluations;
  if (control.on_step) control.on_step(s->step);
  s->result.steps.push_back(std::move(s->step));
  s->step_models.push_back(s->fit.sim->model());
}

ResumePoint Snapshot(const LoopState& s) {
  ResumePoint p;
  p.steps = s.result.steps;
  p.step_models = s.step_models;
  p.current = s.step;
  // A resume point holds no series (resume.h): they are simulated again on restore.
  for (Step& step : p.steps) step.diagnosis = {};
  p.current.diagnosis = {};
  p.model = s.fit.sim->model();
  p.cost = s.fit.cost;
  p.applied = s.applied;
  p.removed = s.removed;
  p.adds = s.adds;
  p.evaluations = s.result.evaluations;
  p.initial_validation_error = s.result.initial_validation_error;
  return p;
}

// The series of a stored step, simulated again at its fitted point.
absl::StatusOr<PointResponse> SeriesAgain(const IdentificationProblem& problem,
                                          const Simulation& sim, const Step& step,
                                          Evaluator& evaluator, const RunControl& control) {
  const Eigen::VectorXd x = FittedPoint(step);
  Objective objective(sim, evaluator, problem, control, Range(0, static_cast<int>(x.size())), x,
                      step.index, absl::StrCat("resume: series of step ", step.index));
  SPRUNG_ASSIGN_OR_RETURN(PointResponse r, objective.Response(x));
  if (!r.ok) {
    return absl::FailedPreconditionError(absl::StrCat(
        "resuming: step ", step.index, "'s fitted point no longer simulates: ", r.message));
  }
  return r;
}

// The loop's state at `p`, its series simulated again (resume.h).
absl::StatusOr<LoopState> Restore(const IdentificationProblem& problem, const ResumePoint& p,
                                  Evaluator& evaluator, const RunControl& control) {
  if (p.step_models.size() != p.steps.size()) {
    return absl::InvalidArgumentError(absl::StrCat("resume point: ", p.steps.size(),
                                                   " steps but ", p.step_models.size(),
                                                   " step models"));
  }
  LoopState s;
  s.result.name = problem.name;
  s.result.initial_validation_error = p.initial_validation_error;
  s.result.evaluations = p.evaluations;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Simulation> sim,
                            Simulation::Create(problem, p.step_models[i]));
    SPRUNG_ASSIGN_OR_RETURN(PointResponse r,
                            SeriesAgain(problem, *sim, p.steps[i], evaluator, control));
    s.result.steps.push_back(p.steps[i]);
    s.result.steps.back().diagnosis = Diagnose(*sim, r);
  }
  s.step_models = p.step_models;
  SPRUNG_ASSIGN_OR_RETURN(s.fit.sim, Simulation::Create(problem, p.model));
  SPRUNG_ASSIGN_OR_RETURN(s.fit.response,
                          SeriesAgain(problem, *s.fit.sim, p.current, evaluator, control));
  s.fit.x = FittedPoint(p.current);
  s.fit.summary = p.current.fit;
  s.fit.cost = p.cost;
  s.step = p.current;
  s.step.diagnosis = Diagnose(*s.fit.sim, s.fit.response);
  s.applied = p.applied;
  s.removed = p.removed;
  s.adds = p.adds;
  for (const Effect& e : s.applied) s.result.effects.push_back(e.name);
  return s;
}

}  // namespace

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
