#include "coordinator/identification/loop_state.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "Eigen/Core"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "coordinator/identification/diagnosis.h"
#include "coordinator/identification/objective.h"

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

}  // namespace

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

}  // namespace sprung::coordinator::identification
