#include "coordinator/identification/screening.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "Eigen/Core"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "coordinator/identification/acceptance.h"
#include "coordinator/identification/levenberg_marquardt.h"
#include "coordinator/identification/objective.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {
namespace {

// The screening fit: a short Levenberg-Marquardt from `start` with every parameter free.
absl::StatusOr<LmResult> Screen(const IdentificationProblem& problem, const Simulation& sim,
                                const Eigen::VectorXd& start, Evaluator& evaluator,
                                const RunControl& control, int index, const std::string& phase,
                                int* evaluations) {
  Objective objective(sim, evaluator, problem, control,
                      Range(0, static_cast<int>(start.size())), start, index, phase);
  LmOptions options;
  options.max_iterations = problem.budget.screen_lm_iterations;
  options.cost_tolerance = 1e-4;
  options.uncertainty = false;
  absl::StatusOr<LmResult> lm =
      LevenbergMarquardt(objective.Residuals(), start, objective.Bound(false),
                         objective.Bound(true), objective.Names(), options);
  *evaluations += objective.evaluations();
  return lm;
}

// Starts of a candidate's refit other than its screened point, which a short fit may have left
// in the wrong basin of the effect's own parameters: a short global search over the effect's
// own parameters with the rest held at the screened point, and again with the earlier
// effects' strengths released to zero (an earlier imitation may sit where the new effect
// belongs). Returns the one of these and the screened point with the lowest cost.
absl::StatusOr<Eigen::VectorXd> BestStart(const IdentificationProblem& problem,
                                          const Simulation& sim, const Effect& effect,
                                          const std::vector<Effect>& applied,
                                          const Eigen::VectorXd& screened, double screened_cost,
                                          Evaluator& evaluator, const RunControl& control,
                                          int index, int* evaluations) {
  const int k = static_cast<int>(screened.size());
  const int own = static_cast<int>(effect.free.size());
  if (problem.budget.start_generations <= 0 || own == 0) return screened;
  Eigen::VectorXd released = screened;
  const std::vector<FitParameter>& parameters = sim.model().parameters;
  for (const Effect& e : applied) {
    for (const EffectRole& role : e.free) {
      if (!role.strength) continue;
      const std::string name = absl::StrCat(e.name, ".", role.role);
      for (int i = 0; i < k; ++i) {
        if (parameters[i].name == name) {
          released[i] = std::clamp(0.0, parameters[i].lower, parameters[i].upper);
        }
      }
    }
  }
  FitBudget search = problem.budget;
  search.islands = 2;
  search.island_size = 8;
  search.generations = problem.budget.start_generations;
  Eigen::VectorXd best = screened;
  double best_cost = screened_cost;
  for (const Eigen::VectorXd* base : {&screened, static_cast<const Eigen::VectorXd*>(&released)}) {
    if (base == &released && applied.empty()) break;
    const std::string phase =
        absl::StrCat("start ", effect.name, base == &released ? " (earlier released)" : "");
    Objective own_box(sim, evaluator, problem, control, Range(k - own, k), *base, index, phase);
    SPRUNG_ASSIGN_OR_RETURN(Eigen::VectorXd found,
                            GlobalSearch(own_box, own_box.Sub(*base), search));
    const Eigen::VectorXd point = own_box.Full(found);
    SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> r,
                            own_box.Residuals()({found}));
    *evaluations += own_box.evaluations();
    if (r[0].has_value() && r[0]->squaredNorm() < best_cost) {
      best_cost = r[0]->squaredNorm();
      best = point;
    }
  }
  return best;
}

}  // namespace

absl::StatusOr<Trial> TryEffects(const IdentificationProblem& problem,
                                 const std::vector<Effect>& library,
                                 const std::vector<Effect>& applied, const FitOutcome& fit,
                                 Evaluator& evaluator, const RunControl& control,
                                 const absl::Status& observer, int index) {
  Trial trial;
  std::vector<std::unique_ptr<Simulation>> sims;
  std::vector<double> screened_costs;
  std::vector<ModelUnderTest> models;
  std::vector<Eigen::VectorXd> starts;
  for (const Effect& effect : library) {
    ModelUnderTest m = fit.sim->model();
    std::vector<double> values(fit.x.data(), fit.x.data() + fit.x.size());
    ApplyEffect(effect, problem.sites, problem.sites.damping_parameter, &m.model, &m.parameters, &values);
    Eigen::VectorXd full = Eigen::Map<Eigen::VectorXd>(values.data(), values.size());
    CandidateScore score;
    score.effect = effect.name;
    score.description = effect.description;
    absl::StatusOr<std::unique_ptr<Simulation>> sim = Simulation::Create(problem, m);
    double screened_cost = INFINITY;
    if (!sim.ok()) {
      score.verdict = absl::StrCat("not applicable: ", sim.status().message());
    } else {
      // Every parameter is free, not only the effect's: the fit without the effect has partly
      // absorbed it (a hidden cubic term stiffened the fitted ks by 26 %), and with the base
      // held there the right effect explains little and ranks below imitations.
      absl::StatusOr<LmResult> lm = Screen(problem, **sim, full, evaluator, control, index,
                                           absl::StrCat("screen ", effect.name),
                                           &trial.evaluations);
      if (!lm.ok()) {
        if (absl::IsCancelled(lm.status())) return lm.status();
        SPRUNG_RETURN_IF_ERROR(observer);
        score.verdict = absl::StrCat("screening failed: ", lm.status().message());
      } else {
        score.screened_error = std::sqrt(lm->cost);
        score.explained = fit.cost > 0 ? 1.0 - lm->cost / fit.cost : 0.0;
        screened_cost = lm->cost;
        full = lm->x;
      }
    }
    trial.scores.push_back(score);
    models.push_back(std::move(m));
    starts.push_back(full);
    sims.push_back(sim.ok() ? std::move(*sim) : nullptr);
    screened_costs.push_back(screened_cost);
  }
  // Rank by how much of the residual each explains; refit the best few with everything free.
  std::vector<int> order = Range(0, static_cast<int>(trial.scores.size()));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return trial.scores[a].explained > trial.scores[b].explained;
  });
  int refits = 0;
  for (int i : order) {
    CandidateScore& c = trial.scores[i];
    if (refits >= problem.budget.max_refits || c.explained < problem.budget.min_explained) {
      if (c.verdict.empty()) {
        c.verdict = c.explained < problem.budget.min_explained
                        ? absl::StrFormat("explains %.2f %% of the residual in screening, below "
                                          "%.2f %%",
                                          100 * c.explained, 100 * problem.budget.min_explained)
                        : "not refitted (ranked below the refit budget)";
      }
      continue;
    }
    if (sims[i] == nullptr) continue;  // not applicable: its verdict says why
    ++refits;
    absl::StatusOr<Eigen::VectorXd> start =
        BestStart(problem, *sims[i], library[i], applied, starts[i], screened_costs[i],
                  evaluator, control, index, &trial.evaluations);
    if (!start.ok()) {
      if (absl::IsCancelled(start.status())) return start.status();
      SPRUNG_RETURN_IF_ERROR(observer);
      start = starts[i];  // a failed search leaves the screened start
    }
    absl::StatusOr<FitOutcome> refit =
        FitAll(problem, models[i], *start, false, problem.budget.lm_iterations, evaluator,
               control, index, absl::StrCat("refit ", c.effect));
    if (!refit.ok()) {
      if (absl::IsCancelled(refit.status())) return refit.status();
      SPRUNG_RETURN_IF_ERROR(observer);
      c.verdict = absl::StrCat("refit failed: ", refit.status().message());
      continue;
    }
    trial.evaluations += refit->evaluations;
    c.refitted = true;
    c.fit_error = refit->summary.fit_error;
    c.validation_error = refit->summary.validation_error;
    c.delta_bic = refit->summary.bic - fit.summary.bic;
    const double gain = 1.0 - c.validation_error / fit.summary.validation_error;
    c.verdict = Refusal(problem.acceptance, library, c.effect, fit.summary, refit->summary, gain,
                        c.delta_bic);
    if (c.verdict.empty()) {
      c.accepted = true;
      c.verdict = absl::StrFormat("validation error -%.1f %%, BIC %.1f", 100 * gain, c.delta_bic);
      // Of the accepted ones, the lowest information criterion wins.
      if (trial.best < 0 || refit->summary.bic < trial.best_fit->summary.bic) {
        trial.best = i;
        trial.best_fit = std::move(*refit);
      }
    }
  }
  return trial;
}

}  // namespace sprung::coordinator::identification
