#include "coordinator/identification/fit.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/identification/levenberg_marquardt.h"

namespace sprung::coordinator::identification {
namespace {

FitSummary Summarise(const ModelUnderTest& model, const LmResult& lm, double validation_error,
                     int n) {
  FitSummary s;
  const int k = static_cast<int>(lm.x.size());
  for (int i = 0; i < k; ++i) {
    const FitParameter& p = model.parameters[i];
    s.parameters.push_back({p.name, lm.x[i], lm.std_error[i], p.lower, p.upper});
  }
  for (int i = 0; i < k; ++i) {
    std::vector<double> row;
    for (int j = 0; j < k; ++j) row.push_back(lm.correlation(i, j));
    s.correlation.push_back(std::move(row));
  }
  s.warnings = lm.warnings;
  s.fit_error = std::sqrt(lm.cost);
  s.validation_error = validation_error;
  s.n = n;
  s.k = k;
  s.bic = Bic(lm.cost, n, k);
  s.lm_iterations = lm.iterations;
  s.condition = lm.condition;
  return s;
}

}  // namespace

absl::StatusOr<Eigen::VectorXd> GlobalSearch(Objective& objective, const Eigen::VectorXd& start,
                                             const FitBudget& budget) {
  const Eigen::VectorXd lo = objective.Bound(false), hi = objective.Bound(true);
  Problem problem;
  const std::vector<std::string> names = objective.Names();
  for (int i = 0; i < lo.size(); ++i) problem.variables.push_back({names[i], lo[i], hi[i], false, {}});
  MigaOptions options;
  options.num_islands = budget.islands;
  options.subpopulation_size = budget.island_size;
  options.generations = budget.generations;
  options.seed = budget.seed;
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Miga> miga, Miga::Create(problem, options));
  BatchResiduals residuals = objective.Residuals();
  while (!miga->Done()) {
    const std::vector<CandidatePoint> batch = miga->Ask();
    std::vector<Eigen::VectorXd> points;
    for (const CandidatePoint& c : batch) points.push_back(Eigen::Map<const Eigen::VectorXd>(c.x.data(), c.x.size()));
    SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> rs, residuals(points));
    std::vector<PointResult> results;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      PointResult r;
      r.id = batch[i].id;
      r.ok = rs[i].has_value();
      if (r.ok) r.objectives = {rs[i]->squaredNorm()};
      results.push_back(std::move(r));
    }
    SPRUNG_RETURN_IF_ERROR(miga->Tell(results));
  }
  const std::vector<FrontMember> front = miga->Front();
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> r0, residuals({start}));
  if (front.empty()) return start;
  const double start_cost = r0[0].has_value() ? r0[0]->squaredNorm() : INFINITY;
  if (start_cost <= front[0].objectives[0]) return start;
  return Eigen::Map<const Eigen::VectorXd>(front[0].x.data(), front[0].x.size()).eval();
}

double Bic(double cost, int n, int k) {
  return n * std::log(std::max(cost, 1e-300) / n) + k * std::log(static_cast<double>(n));
}



absl::StatusOr<FitOutcome> FitAll(const IdentificationProblem& problem, ModelUnderTest model,
                                  const Eigen::VectorXd& start, bool global, int iterations,
                                  Evaluator& evaluator, const RunControl& control, int step,
                                  const std::string& what) {
  FitOutcome out;
  SPRUNG_ASSIGN_OR_RETURN(out.sim, Simulation::Create(problem, std::move(model)));
  const int k = static_cast<int>(start.size());
  Objective objective(*out.sim, evaluator, problem, control, Range(0, k), start, step,
                      absl::StrCat(what, ": global search"));
  Eigen::VectorXd x = start;
  if (global && problem.budget.generations > 0) {
    SPRUNG_ASSIGN_OR_RETURN(x, GlobalSearch(objective, start, problem.budget));
  }
  objective.set_phase(absl::StrCat(what, ": least squares"));
  LmOptions options;
  options.max_iterations = iterations;
  options.cost_tolerance = 1e-10;
  SPRUNG_ASSIGN_OR_RETURN(LmResult lm, LevenbergMarquardt(objective.Residuals(), x,
                                                          objective.Bound(false),
                                                          objective.Bound(true),
                                                          objective.Names(), options));
  SPRUNG_ASSIGN_OR_RETURN(out.response, objective.Response(lm.x));
  if (!out.response.ok) return absl::InternalError("the fitted point failed: " + out.response.message);
  out.x = lm.x;
  out.summary = Summarise(out.sim->model(), lm, out.response.validation_error,
                          static_cast<int>(lm.residual.size()));
  out.cost = lm.cost;
  // The fit error reported is the fitted point's own evaluation, the one stored with the
  // study, not sqrt(lm.cost): that sum runs in another order (the last bits differ with the
  // data), and with constraints it carries their penalties as well.
  out.summary.fit_error = out.response.fit_error;
  for (std::size_t c = 0; c < problem.constraints.size(); ++c) {
    const OutputLimit& limit = problem.constraints[c];
    LimitCheck check{LimitName(limit), out.response.limit_values[c], limit.bound, limit.at_least,
                     out.response.limit_violations[c]};
    if (check.violation > 0.0) {
      out.summary.warnings.push_back(absl::StrFormat(
          "constraint %s violated: %.6g %s %.6g", check.name, check.value,
          limit.at_least ? "<" : ">", check.bound));
    }
    out.summary.constraints.push_back(std::move(check));
  }
  out.evaluations = objective.evaluations();
  return out;
}

Eigen::VectorXd StartValues(const ModelUnderTest& model) {
  Eigen::VectorXd x(static_cast<int>(model.parameters.size()));
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    const FitParameter& p = model.parameters[i];
    x[static_cast<int>(i)] = std::isfinite(p.initial) ? p.initial : 0.5 * (p.lower + p.upper);
  }
  return x;
}

}  // namespace sprung::coordinator::identification
