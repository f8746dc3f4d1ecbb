#include "coordinator/identification/elimination.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "coordinator/identification/acceptance.h"

namespace sprung::coordinator::identification {
namespace {

// The model of the problem with `applied` except applied[skip], started from the current
// fit's values where it has them.
void WithoutEffect(const IdentificationProblem& problem, const std::vector<Effect>& applied,
                   int skip, const FitOutcome& fit, ModelUnderTest* model, Eigen::VectorXd* start) {
  *model = ModelUnderTest{problem.model, problem.parameters};
  const Eigen::VectorXd initial = StartValues(*model);
  std::vector<double> values(initial.data(), initial.data() + initial.size());
  for (int e = 0; e < static_cast<int>(applied.size()); ++e) {
    if (e == skip) continue;
    ApplyEffect(applied[e], problem.sites, problem.sites.damping_parameter, &model->model,
                &model->parameters, &values);
  }
  const std::vector<FitParameter>& now = fit.sim->model().parameters;
  for (std::size_t i = 0; i < model->parameters.size(); ++i) {
    for (std::size_t j = 0; j < now.size(); ++j) {
      if (now[j].name == model->parameters[i].name) values[i] = fit.x[static_cast<int>(j)];
    }
  }
  *start = Eigen::Map<Eigen::VectorXd>(values.data(), values.size());
}

}  // namespace

absl::StatusOr<Removal> TryRemovals(const IdentificationProblem& problem,
                                    const std::vector<Effect>& applied, const FitOutcome& fit,
                                    Evaluator& evaluator, const RunControl& control,
                                    const absl::Status& observer, int index) {
  Removal removal;
  for (int e = 0; e + 1 < static_cast<int>(applied.size()); ++e) {
    ModelUnderTest model;
    Eigen::VectorXd start;
    WithoutEffect(problem, applied, e, fit, &model, &start);
    absl::StatusOr<FitOutcome> refit =
        FitAll(problem, std::move(model), start, false, problem.budget.lm_iterations, evaluator,
               control, index, absl::StrCat("drop ", applied[e].name));
    if (!refit.ok()) {
      if (absl::IsCancelled(refit.status())) return refit.status();
      SPRUNG_RETURN_IF_ERROR(observer);
      continue;  // a model that does not run without it keeps it
    }
    removal.evaluations += refit->evaluations;
    const bool bic = refit->summary.bic < fit.summary.bic + problem.acceptance.min_bic_drop;
    const bool validation = refit->summary.validation_error <
                            fit.summary.validation_error * (1.0 + problem.acceptance.min_validation_gain);
    if (!bic || !validation || !WorseLimit(fit.summary, refit->summary).empty()) continue;
    if (removal.which < 0 || refit->summary.bic < removal.fit->summary.bic) {
      removal.which = e;
      removal.fit = std::move(*refit);
    }
  }
  return removal;
}

}  // namespace sprung::coordinator::identification
