#include "coordinator/identification/identify.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/levenberg_marquardt.h"
#include "coordinator/identification/simulation.h"
#include "worker/sim/metrics/welch.h"

namespace sprung::coordinator::identification {
namespace {

// Evaluates points of a subspace: `free` indices vary, the rest stay at `base`. Every batch
// is reported to the run's observer with the step and phase it belongs to.
class Objective {
 public:
  Objective(const Simulation& sim, Evaluator& evaluator, const IdentificationProblem& problem,
            const RunControl& control, std::vector<int> free, Eigen::VectorXd base, int step,
            std::string phase)
      : sim_(sim),
        evaluator_(evaluator),
        on_evaluated_(control.on_evaluated),
        free_(std::move(free)),
        base_(std::move(base)),
        step_(step),
        phase_(std::move(phase)) {
    control_.batch_size = problem.budget.batch_size;
    control_.cancelled = control.cancelled;
    control_.on_waiting = control.on_waiting;
  }

  void set_phase(std::string phase) { phase_ = std::move(phase); }

  Eigen::VectorXd Full(const Eigen::VectorXd& sub) const {
    Eigen::VectorXd x = base_;
    for (std::size_t i = 0; i < free_.size(); ++i) x[free_[i]] = sub[static_cast<int>(i)];
    return x;
  }
  Eigen::VectorXd Sub(const Eigen::VectorXd& full) const {
    Eigen::VectorXd s(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) s[static_cast<int>(i)] = full[free_[i]];
    return s;
  }
  Eigen::VectorXd Bound(bool upper) const {
    Eigen::VectorXd b(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) {
      const FitParameter& p = sim_.model().parameters[free_[i]];
      b[static_cast<int>(i)] = upper ? p.upper : p.lower;
    }
    return b;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> n;
    for (int i : free_) n.push_back(sim_.model().parameters[i].name);
    return n;
  }

  BatchResiduals Residuals() {
    return [this](const std::vector<Eigen::VectorXd>& subs)
               -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
      std::vector<Eigen::VectorXd> full;
      for (const Eigen::VectorXd& s : subs) full.push_back(Full(s));
      SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs, Run(full, false));
      std::vector<std::optional<Eigen::VectorXd>> out;
      for (PointResponse& r : rs) {
        if (r.ok) {
          out.emplace_back(std::move(r.residual));
        } else {
          out.emplace_back(std::nullopt);
        }
      }
      return out;
    };
  }

  // Full response (with series) of one full point.
  absl::StatusOr<PointResponse> Response(const Eigen::VectorXd& full) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs, Run({full}, true));
    return std::move(rs[0]);
  }

  int evaluations() const { return evaluations_; }

 private:
  absl::StatusOr<std::vector<PointResponse>> Run(const std::vector<Eigen::VectorXd>& full,
                                                 bool keep_series) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs,
                            sim_.Run(full, evaluator_, control_, keep_series));
    evaluations_ += static_cast<int>(full.size());
    if (on_evaluated_) {
      EvaluatedBatch batch;
      batch.step = step_;
      batch.phase = phase_;
      batch.parameters = &sim_.model().parameters;
      batch.points = &full;
      batch.responses = &rs;
      SPRUNG_RETURN_IF_ERROR(on_evaluated_(batch));
    }
    return rs;
  }

  const Simulation& sim_;
  Evaluator& evaluator_;
  const std::function<absl::Status(const EvaluatedBatch&)>& on_evaluated_;
  EvaluateControl control_;
  std::vector<int> free_;
  Eigen::VectorXd base_;
  int step_ = 0;
  std::string phase_;
  int evaluations_ = 0;
};

std::vector<int> Range(int begin, int end) {
  std::vector<int> v;
  for (int i = begin; i < end; ++i) v.push_back(i);
  return v;
}

// MIGA over the free box; returns the better of its best point and `start`.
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

// Refines all parameters of `model` from `start` (after an optional global search).
struct FitOutcome {
  std::unique_ptr<Simulation> sim;
  Eigen::VectorXd x;
  FitSummary summary;
  PointResponse response;  // with series
  double cost = 0.0;       // least-squares cost at x (data and constraint penalties)
  int evaluations = 0;
};

// `step` and `what` ("nominal", "refit bump_stop") label the evaluations.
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

std::vector<double> Derivative(const std::vector<double>& x, double fs) {
  std::vector<double> v(x.size(), 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, x.size() - 1);
    if (b > a) v[k] = (x[b] - x[a]) * fs / static_cast<double>(b - a);
  }
  return v;
}

double Rms(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0.0, m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size()));
}

Diagnosis Diagnose(const Simulation& sim, const PointResponse& r) {
  Diagnosis d;
  const Window& w = sim.fit_window();
  d.sample_rate = w.sample_rate;
  d.measured = w.measured[0];
  d.simulated = r.fit_outputs[0];
  for (std::size_t k = 0; k < d.measured.size(); ++k) d.residual.push_back(d.simulated[k] - d.measured[k]);
  if (d.residual.size() >= 16) {
    const sim::Spectrum res = sim::Welch(d.residual, w.sample_rate);
    const sim::Spectrum meas = sim::Welch(d.measured, w.sample_rate);
    for (std::size_t k = 0; k < res.psd.size(); ++k) {
      d.frequency.push_back(static_cast<double>(k) * res.df);
      d.residual_psd.push_back(res.psd[k]);
      d.measured_psd.push_back(meas.psd[k]);
    }
  }
  d.deflection = r.deflection;
  if (!r.deflection.empty()) d.velocity = Derivative(r.deflection, w.sample_rate);
  d.validation_measured = sim.validation_window().measured[0];
  d.validation_simulated = r.validation_outputs[0];
  return d;
}

MotionScales Scales(const IdentificationProblem& problem, const Diagnosis& d,
                    const PointResponse& r) {
  MotionScales s;
  s.sample_interval = 1.0 / d.sample_rate;
  s.friction_velocity = problem.sites.friction_velocity;
  if (!d.deflection.empty()) {
    s.deflection_rms = std::max(Rms(d.deflection), 1e-9);
    double mx = 0.0;
    for (double x : d.deflection) mx = std::max(mx, std::abs(x));
    s.deflection_max = mx;
    s.velocity_rms = std::max(Rms(d.velocity), 1e-9);
  }
  if (!r.force.empty()) s.force_rms = std::max(Rms(r.force), 1e-9);
  if (!problem.sites.command_output.empty()) {
    // The command is an input: any simulated series of it equals the measured channel, so the
    // scale is taken from the mapped input column directly.
    for (const ChannelMap& m : problem.inputs) {
      const Record* rec = nullptr;
      for (const Record& x : problem.records) {
        if (x.name == problem.fit.record) rec = &x;
      }
      if (rec != nullptr && m.target == "command") {
        std::vector<double> u;
        for (double v : rec->columns.at(m.column)) u.push_back(m.scale * v + m.offset);
        double sq = 0.0;
        for (double v : u) sq += v * v;
        s.command_rms = std::sqrt(sq / static_cast<double>(u.size()));
      }
    }
  }
  return s;
}

// Empty when `refit` keeps every constraint at least as well as `current`; else which not.
std::string WorseLimit(const FitSummary& current, const FitSummary& refit) {
  for (std::size_t c = 0; c < refit.constraints.size(); ++c) {
    const LimitCheck& now = refit.constraints[c];
    if (now.violation > current.constraints[c].violation * (1.0 + 1e-9)) {
      return absl::StrFormat("violates constraint %s: %.6g %s %.6g", now.name, now.value,
                             now.at_least ? "<" : ">", now.bound);
    }
  }
  return "";
}

// Empty when the effect's strength parameters are significant; else why not.
std::string Insignificant(const std::vector<Effect>& library, const std::string& effect,
                          const FitSummary& fit, double min_z) {
  for (const Effect& e : library) {
    if (e.name != effect) continue;
    for (const EffectRole& role : e.free) {
      if (!role.strength) continue;
      const std::string name = absl::StrCat(e.name, ".", role.role);
      for (const ParameterEstimate& p : fit.parameters) {
        if (p.name != name) continue;
        const double z = p.std_error > 0 ? std::abs(p.value) / p.std_error : INFINITY;
        if (!(z > min_z)) {
          return absl::StrFormat("%s = %.4g +- %.3g is not significant (|z| = %.2f <= %.1f)",
                                 name, p.value, p.std_error, z, min_z);
        }
      }
    }
  }
  return "";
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
  }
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
  IdentificationResult result;
  result.name = problem.name;
  ModelUnderTest current{problem.model, problem.parameters};
  Eigen::VectorXd x(static_cast<int>(current.parameters.size()));
  for (std::size_t i = 0; i < current.parameters.size(); ++i) {
    const FitParameter& p = current.parameters[i];
    x[static_cast<int>(i)] = std::isfinite(p.initial) ? p.initial : 0.5 * (p.lower + p.upper);
  }
  SPRUNG_ASSIGN_OR_RETURN(FitOutcome fit, FitAll(problem, current, x, true,
                                                 problem.budget.lm_iterations, evaluator, control,
                                                 0, "nominal"));
  Step step;
  step.description = "nominal model";
  step.fit = fit.summary;
  step.model = fit.sim->model().model;
  step.diagnosis = Diagnose(*fit.sim, fit.response);
  step.evaluations = fit.evaluations;
  result.initial_validation_error = fit.summary.validation_error;

  for (int s = 1; s <= problem.budget.max_effects + 1; ++s) {
    if (control.cancelled != nullptr && control.cancelled->load()) {
      return absl::CancelledError("identification cancelled");
    }
    // Screen every candidate: a short fit of the model with it, from the current fit.
    std::vector<CandidateScore> scores;
    std::vector<ModelUnderTest> models;
    std::vector<Eigen::VectorXd> starts;
    const bool may_add = s <= problem.budget.max_effects;
    const std::vector<Effect> library =
        may_add ? BuildLibrary(problem.sites, Scales(problem, step.diagnosis, fit.response),
                               problem.sites.damping_parameter)
                : std::vector<Effect>{};
    const double cost = fit.cost;
    for (const Effect& effect : library) {
      if (std::find(result.effects.begin(), result.effects.end(), effect.name) != result.effects.end()) {
        continue;
      }
      if (effect.takes_over_damping &&
          std::find(result.effects.begin(), result.effects.end(), "series_compliance") != result.effects.end()) {
        continue;
      }
      ModelUnderTest m = fit.sim->model();
      std::vector<double> values(fit.x.data(), fit.x.data() + fit.x.size());
      ApplyEffect(effect, problem.sites, problem.sites.damping_parameter, &m.model, &m.parameters, &values);
      Eigen::VectorXd full = Eigen::Map<Eigen::VectorXd>(values.data(), values.size());
      CandidateScore score;
      score.effect = effect.name;
      score.description = effect.description;
      absl::StatusOr<std::unique_ptr<Simulation>> sim = Simulation::Create(problem, m);
      if (!sim.ok()) {
        score.verdict = absl::StrCat("not applicable: ", sim.status().message());
        scores.push_back(score);
        models.push_back(m);
        starts.push_back(full);
        continue;
      }
      // Every parameter is free, not only the effect's: the fit without the effect has partly
      // absorbed it (a hidden cubic term stiffened the fitted ks by 26 %), and with the base
      // held there the right effect explains little and ranks below imitations.
      Objective objective(**sim, evaluator, problem, control,
                          Range(0, static_cast<int>(m.parameters.size())), full, s,
                          absl::StrCat("screen ", effect.name));
      LmOptions options;
      options.max_iterations = problem.budget.screen_lm_iterations;
      options.cost_tolerance = 1e-4;
      options.uncertainty = false;
      absl::StatusOr<LmResult> lm =
          LevenbergMarquardt(objective.Residuals(), objective.Sub(full), objective.Bound(false),
                             objective.Bound(true), objective.Names(), options);
      step.evaluations += objective.evaluations();
      if (!lm.ok()) {
        if (absl::IsCancelled(lm.status())) return lm.status();
        SPRUNG_RETURN_IF_ERROR(observer);
        score.verdict = absl::StrCat("screening failed: ", lm.status().message());
      } else {
        score.screened_error = std::sqrt(lm->cost);
        score.explained = cost > 0 ? 1.0 - lm->cost / cost : 0.0;
        full = objective.Full(lm->x);
      }
      scores.push_back(score);
      models.push_back(std::move(m));
      starts.push_back(full);
    }
    // Rank by how much of the residual each explains; refit the best few with everything free.
    std::vector<int> order = Range(0, static_cast<int>(scores.size()));
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return scores[a].explained > scores[b].explained; });
    int best = -1;
    std::optional<FitOutcome> best_fit;
    int refits = 0;
    for (int i : order) {
      CandidateScore& c = scores[i];
      if (refits >= problem.budget.max_refits ||
          c.explained < problem.budget.min_explained) {
        if (c.verdict.empty()) {
          c.verdict = c.explained < problem.budget.min_explained
                          ? absl::StrFormat("explains %.2f %% of the residual in screening, below "
                                            "%.2f %%",
                                            100 * c.explained, 100 * problem.budget.min_explained)
                          : "not refitted (ranked below the refit budget)";
        }
        continue;
      }
      ++refits;
      absl::StatusOr<FitOutcome> refit =
          FitAll(problem, models[i], starts[i], false, problem.budget.lm_iterations, evaluator,
                 control, s, absl::StrCat("refit ", c.effect));
      if (!refit.ok()) {
        if (absl::IsCancelled(refit.status())) return refit.status();
        SPRUNG_RETURN_IF_ERROR(observer);
        c.verdict = absl::StrCat("refit failed: ", refit.status().message());
        continue;
      }
      step.evaluations += refit->evaluations;
      c.refitted = true;
      c.fit_error = refit->summary.fit_error;
      c.validation_error = refit->summary.validation_error;
      c.delta_bic = refit->summary.bic - fit.summary.bic;
      const double gain = 1.0 - c.validation_error / fit.summary.validation_error;
      if (const std::string worse = WorseLimit(fit.summary, refit->summary); !worse.empty()) {
        c.verdict = worse;
      } else if (gain < problem.acceptance.min_validation_gain) {
        c.verdict = absl::StrFormat("validation error gain %.2f %% below %.2f %%", 100 * gain,
                                    100 * problem.acceptance.min_validation_gain);
      } else if (const std::string weak = Insignificant(library, c.effect, refit->summary,
                                                        problem.acceptance.min_z);
                 !weak.empty()) {
        c.verdict = weak;
      } else if (c.delta_bic > -problem.acceptance.min_bic_drop) {
        c.verdict = absl::StrFormat("BIC change %.1f not below -%.1f", c.delta_bic,
                                    problem.acceptance.min_bic_drop);
      } else {
        c.accepted = true;
        c.verdict = absl::StrFormat("validation error -%.1f %%, BIC %.1f", 100 * gain, c.delta_bic);
        // Of the accepted ones, the lowest information criterion wins.
        if (best < 0 || refit->summary.bic < best_fit->summary.bic) {
          best = i;
          best_fit = std::move(*refit);
        }
      }
    }
    step.candidates = scores;
    result.evaluations += step.evaluations;
    if (control.on_step) control.on_step(step);
    result.steps.push_back(std::move(step));
    if (best < 0) break;
    // The accepted effect becomes the next step.
    const Step& prev = result.steps.back();
    Step next;
    next.index = s;
    next.effect = scores[best].effect;
    next.description = scores[best].description;
    next.fit = best_fit->summary;
    next.model = best_fit->sim->model().model;
    next.delta_bic = best_fit->summary.bic - prev.fit.bic;
    for (const ParameterEstimate& before : prev.fit.parameters) {
      for (const ParameterEstimate& now : next.fit.parameters) {
        if (now.name == before.name) {
          next.moved.push_back({now.name, before.value != 0.0 ? now.value / before.value - 1.0 : 0.0});
        }
      }
    }
    next.diagnosis = Diagnose(*best_fit->sim, best_fit->response);
    result.effects.push_back(next.effect);
    fit = std::move(*best_fit);
    step = std::move(next);
  }
  result.final_validation_error = result.steps.back().fit.validation_error;
  return result;
}

}  // namespace sprung::coordinator::identification
