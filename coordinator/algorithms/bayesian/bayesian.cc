#include "coordinator/algorithms/bayesian/bayesian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/batch.h"
#include "coordinator/algorithms/bayesian/acquisition.h"
#include "coordinator/algorithms/bayesian/acquisition_search.h"
#include "coordinator/algorithms/bayesian/gaussian_process.h"
#include "coordinator/algorithms/bayesian/hyperparameter_fit.h"
#include "coordinator/algorithms/bayesian/hypervolume_improvement.h"
#include "coordinator/algorithms/bayesian/latin_hypercube.h"
#include "coordinator/algorithms/bayesian/unit_box.h"
#include "coordinator/algorithms/state_codec.h"
#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {
namespace {

using nlohmann::json;

constexpr char kFormat[] = "sprung.bayesian.v1";
constexpr double kInf = std::numeric_limits<double>::infinity();

// Up to this many GP points the hyperparameters are re-fitted, multi-start, at every Ask: a
// fit then costs well under a second. Beyond it, see refit_interval.
constexpr int kAlwaysRefitPoints = 200;

absl::Status Invalid(const std::string& field, const std::string& why) {
  return FieldError(absl::StrCat("BayesianOptions.", field), why);
}

bool Feasible(const Individual& ind) { return ind.ok && ind.total_violation <= 0.0; }

// Output k of a successful evaluation: objectives first, then violations.
double OutputValue(const Individual& ind, int k, int num_objectives) {
  return k < num_objectives ? ind.objectives[k] : ind.violations[k - num_objectives];
}

}  // namespace

absl::Status BayesianOptions::Validate() const {
  if (max_evaluations < 1) return Invalid("max_evaluations", "must be >= 1");
  if (batch_size < 1) return Invalid("batch_size", "must be >= 1");
  if (initial_points.has_value() && *initial_points < 1) {
    return Invalid("initial_points", "must be >= 1 when set");
  }
  if (max_gp_points < 10) return Invalid("max_gp_points", "must be >= 10");
  if (refit_interval < 1) return Invalid("refit_interval", "must be >= 1");
  if (hyper_starts < 0) return Invalid("hyper_starts", "must be >= 0");
  if (hyper_max_evaluations < 1) return Invalid("hyper_max_evaluations", "must be >= 1");
  if (num_candidates < 1) return Invalid("num_candidates", "must be >= 1");
  if (refine_starts < 0) return Invalid("refine_starts", "must be >= 0");
  if (refine_max_evaluations < 1) return Invalid("refine_max_evaluations", "must be >= 1");
  if (mc_samples < 1) return Invalid("mc_samples", "must be >= 1");
  return absl::OkStatus();
}

json BayesianOptions::ToJson() const {
  return json{
      {"max_evaluations", max_evaluations},
      {"batch_size", batch_size},
      {"initial_points", initial_points.has_value() ? json(*initial_points) : json(nullptr)},
      {"max_gp_points", max_gp_points},
      {"refit_interval", refit_interval},
      {"hyper_starts", hyper_starts},
      {"hyper_max_evaluations", hyper_max_evaluations},
      {"num_candidates", num_candidates},
      {"refine_starts", refine_starts},
      {"refine_max_evaluations", refine_max_evaluations},
      {"mc_samples", mc_samples},
      {"enqueue", enqueue},
      {"seed", seed}};
}

absl::StatusOr<std::unique_ptr<BayesianOptimizer>> BayesianOptimizer::Create(
    const Problem& problem, const BayesianOptions& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  SPRUNG_RETURN_IF_ERROR(ValidateProblem(problem));
  for (size_t i = 0; i < options.enqueue.size(); ++i) {
    const std::vector<double>& x = options.enqueue[i];
    const std::string field = absl::StrCat("enqueue[", i, "]");
    if (x.size() != problem.variables.size()) {
      return Invalid(field, absl::StrCat("has ", x.size(), " values, the problem has ",
                                         problem.variables.size(), " variables"));
    }
    for (size_t v = 0; v < x.size(); ++v) {
      const Variable& var = problem.variables[v];
      if (!(x[v] >= var.lower && x[v] <= var.upper)) {
        return Invalid(field, absl::StrCat(var.name, " = ", x[v], " is outside [", var.lower,
                                           ", ", var.upper, "]"));
      }
    }
  }
  if (problem.num_objectives > 3) {
    return FieldError("Problem.num_objectives",
                      absl::StrCat("is ", problem.num_objectives,
                                   "; Bayesian optimisation handles 1 to 3 objectives"));
  }
  return std::unique_ptr<BayesianOptimizer>(new BayesianOptimizer(problem, options));
}

BayesianOptimizer::BayesianOptimizer(const Problem& problem, const BayesianOptions& options)
    : problem_(problem),
      options_(options),
      initial_points_(options.initial_points.value_or(
          std::max(2 * static_cast<int>(problem.variables.size()) + 1, options.batch_size))),
      rng_(options.seed) {}

absl::Status BayesianOptimizer::Seed(
    const std::vector<std::pair<std::vector<double>, PointResult>>& prior) {
  if (generation_ > 0 || !pending_.empty()) {
    return absl::FailedPreconditionError("Seed: must be called before the first Ask");
  }
  std::vector<Individual> added;
  for (size_t i = 0; i < prior.size(); ++i) {
    const auto& [x, r] = prior[i];
    const std::string where = absl::StrCat("Seed: prior[", i, "]");
    if (x.size() != problem_.variables.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, " has ", x.size(), " variables, the problem has ", problem_.variables.size()));
    }
    for (double v : x) {
      if (!std::isfinite(v)) {
        return absl::InvalidArgumentError(absl::StrCat(where, " has a non-finite x"));
      }
    }
    if (r.ok) {
      if (static_cast<int>(r.objectives.size()) != problem_.num_objectives ||
          static_cast<int>(r.violations.size()) != problem_.num_constraints) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " has ", r.objectives.size(), " objectives and ",
                         r.violations.size(), " violations, the problem has ",
                         problem_.num_objectives, " and ", problem_.num_constraints));
      }
      for (double v : r.violations) {
        if (v < 0.0) {
          return absl::InvalidArgumentError(absl::StrCat(where, " has a negative violation"));
        }
      }
    }
    added.push_back(MakeIndividual(CandidatePoint{r.id, 0, 0, x}, r));
  }
  prior_.insert(prior_.end(), added.begin(), added.end());
  return absl::OkStatus();
}

bool BayesianOptimizer::Done() const {
  return static_cast<int>(observations_.size()) >= options_.max_evaluations;
}

std::vector<CandidatePoint> BayesianOptimizer::Ask() {
  if (!pending_.empty() || Done()) return pending_;
  const int remaining = options_.max_evaluations - static_cast<int>(observations_.size());
  if (generation_ == 0) {
    const int ok_prior = static_cast<int>(
        std::count_if(prior_.begin(), prior_.end(), [](const Individual& p) { return p.ok; }));
    const int enqueued = std::min(remaining, static_cast<int>(options_.enqueue.size()));
    const int design =
        std::min(remaining - enqueued, std::max(0, initial_points_ - ok_prior - enqueued));
    if (enqueued + design > 0) {
      for (int i = 0; i < enqueued; ++i) {
        pending_.push_back(CandidatePoint{next_id_++, generation_, 0, options_.enqueue[i]});
      }
      if (design > 0) {
        for (CandidatePoint& c : InitialDesign(design)) pending_.push_back(std::move(c));
      }
      return pending_;
    }
  }
  pending_ = ModelBatch(std::min(options_.batch_size, remaining));
  return pending_;
}

std::vector<CandidatePoint> BayesianOptimizer::InitialDesign(int count) {
  std::vector<CandidatePoint> batch;
  for (std::vector<double>& x : LatinHypercubeDesign(problem_.variables, count, rng_)) {
    batch.push_back(CandidatePoint{next_id_++, generation_, 0, std::move(x)});
  }
  return batch;
}

std::vector<CandidatePoint> BayesianOptimizer::RandomBatch(int count) {
  std::vector<CandidatePoint> batch;
  for (int k = 0; k < count; ++k) {
    batch.push_back(
        CandidatePoint{next_id_++, generation_, 0, RandomPoint(problem_.variables, rng_)});
  }
  return batch;
}

std::vector<int> BayesianOptimizer::GpSubset(const std::vector<const Individual*>& data) {
  const int n = static_cast<int>(data.size());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  if (n <= options_.max_gp_points) return all;
  std::vector<Individual> copies;
  for (const Individual* ind : data) copies.push_back(*ind);
  std::vector<int> ranked;
  for (const std::vector<int>& front : NonDominatedSort(copies)) {
    ranked.insert(ranked.end(), front.begin(), front.end());
  }
  const int best = options_.max_gp_points / 2;
  std::vector<int> chosen(ranked.begin(), ranked.begin() + best);
  std::vector<int> rest(ranked.begin() + best, ranked.end());
  std::sort(rest.begin(), rest.end());  // the sample must not depend on the sort's tie order
  const int spread = options_.max_gp_points - best;
  for (int k = 0; k < spread; ++k) {  // partial Fisher-Yates
    const size_t j = k + rng_.UniformInt(rest.size() - k);
    std::swap(rest[k], rest[j]);
    chosen.push_back(rest[k]);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<CandidatePoint> BayesianOptimizer::ModelBatch(int count) {
  const std::vector<Variable>& vars = problem_.variables;
  const int d = static_cast<int>(vars.size());
  const int m = problem_.num_objectives;
  const int outputs = m + problem_.num_constraints;

  std::vector<const Individual*> data;
  for (const Individual& p : prior_) data.push_back(&p);
  for (const Individual& o : observations_) data.push_back(&o);
  std::vector<double> worst(outputs, -kInf);
  bool any_ok = false;
  for (const Individual* ind : data) {
    if (!ind->ok) continue;
    any_ok = true;
    for (int k = 0; k < outputs; ++k) worst[k] = std::max(worst[k], OutputValue(*ind, k, m));
  }
  if (!any_ok) return RandomBatch(count);

  // Training data: failed points at the worst successful value of each output.
  const std::vector<int> subset = GpSubset(data);
  const int n = static_cast<int>(subset.size());
  Eigen::MatrixXd x(n, d);
  std::vector<Eigen::VectorXd> y(outputs, Eigen::VectorXd(n));
  for (int r = 0; r < n; ++r) {
    const Individual& ind = *data[subset[r]];
    x.row(r) = ToUnit(vars, ind.x).transpose();
    for (int k = 0; k < outputs; ++k) y[k][r] = ind.ok ? OutputValue(ind, k, m) : worst[k];
  }

  const bool have_thetas = static_cast<int>(thetas_.size()) == outputs;
  if (!have_thetas || n <= kAlwaysRefitPoints || asks_since_fit_ + 1 >= options_.refit_interval) {
    const HyperparameterBounds bounds = DefaultHyperparameterBounds(d);
    std::vector<Eigen::VectorXd> fitted;
    for (int k = 0; k < outputs; ++k) {
      double mean = 0.0;
      double scale = 1.0;
      const Eigen::VectorXd ys = GaussianProcess::Standardise(y[k], &mean, &scale);
      std::vector<Eigen::VectorXd> starts{have_thetas ? thetas_[k] : DefaultTheta(d)};
      if (n <= kAlwaysRefitPoints) {
        for (int s = 0; s < options_.hyper_starts; ++s) starts.push_back(RandomTheta(d, rng_));
      }
      fitted.push_back(FitHyperparameters(x, ys, starts, bounds, options_.hyper_max_evaluations));
    }
    thetas_ = std::move(fitted);
    asks_since_fit_ = 0;
  } else {
    ++asks_since_fit_;
  }
  std::vector<GaussianProcess> gps;
  for (int k = 0; k < outputs; ++k) gps.emplace_back(x, y[k], thetas_[k]);

  // Incumbent (1 objective) or front (more), from every feasible evaluation, and the anchors
  // the acquisition search perturbs: the incumbents, or the least-violating point.
  std::vector<const Individual*> feasible;
  for (const Individual* ind : data) {
    if (Feasible(*ind)) feasible.push_back(ind);
  }
  bool has_feasible = !feasible.empty();
  double best = kInf;
  std::vector<std::vector<double>> front;
  std::vector<double> reference(m, 0.0);
  std::vector<Eigen::VectorXd> anchors;
  if (has_feasible) {
    std::vector<std::vector<double>> values;
    for (const Individual* ind : feasible) values.push_back(ind->objectives);
    if (m == 1) {
      const Individual* incumbent = feasible.front();
      for (const Individual* ind : feasible) {
        if (ind->objectives[0] < incumbent->objectives[0]) incumbent = ind;
      }
      best = incumbent->objectives[0];
      anchors.push_back(ToUnit(vars, incumbent->x));
    } else {
      front = NonDominated(values);
      for (const Individual* ind : feasible) {
        if (std::find(front.begin(), front.end(), ind->objectives) != front.end()) {
          anchors.push_back(ToUnit(vars, ind->x));
        }
      }
      for (int j = 0; j < m; ++j) {
        double lo = kInf;
        double hi = -kInf;
        for (const std::vector<double>& v : values) {
          lo = std::min(lo, v[j]);
          hi = std::max(hi, v[j]);
        }
        reference[j] = hi > lo ? hi + 0.1 * (hi - lo) : hi + 1e-6 * std::max(1.0, std::abs(hi));
      }
    }
  } else {
    const Individual* least = nullptr;
    for (const Individual* ind : data) {
      if (ind->ok && (least == nullptr || ind->total_violation < least->total_violation)) {
        least = ind;
      }
    }
    anchors.push_back(ToUnit(vars, least->x));
  }
  std::vector<std::vector<double>> normals;
  if (m >= 3) {
    normals.assign(options_.mc_samples, std::vector<double>(m));
    for (std::vector<double>& e : normals) {
      for (double& v : e) v = rng_.Normal();
    }
  }

  std::vector<double> mean(m);
  std::vector<double> sd(m);
  // log PoF of every constraint; objectives' posteriors into mean and sd.
  auto predict = [&](const Eigen::VectorXd& u) {
    double log_pof = 0.0;
    for (int k = m; k < outputs; ++k) {
      const GpPrediction p = gps[k].Predict(u);
      log_pof += LogProbabilityOfFeasibility(p.mean, std::sqrt(p.variance));
    }
    for (int j = 0; j < m; ++j) {
      const GpPrediction p = gps[j].Predict(u);
      mean[j] = p.mean;
      sd[j] = std::sqrt(p.variance);
    }
    return log_pof;
  };
  auto acquisition = [&](const Eigen::VectorXd& u) -> double {
    const double log_pof = predict(u);
    if (!has_feasible || log_pof == -kInf) return log_pof;
    if (m == 1) return LogExpectedImprovement(mean[0], sd[0], best) + log_pof;
    const double ehvi = m == 2
                            ? ExpectedHypervolumeImprovement2D(front, reference, mean, sd)
                            : MonteCarloHypervolumeImprovement(front, reference, mean, sd, normals);
    return std::log(ehvi) + log_pof;
  };
  // Where the acquisition vanishes everywhere screened (EHVI underflows far behind a front
  // with confident models), the most uncertain feasible-looking point is the useful one.
  auto exploration = [&](const Eigen::VectorXd& u) -> double {
    double value = predict(u);
    for (int j = 0; j < m; ++j) value += std::log(sd[j]);
    return value;
  };

  const AcquisitionSearchOptions search{options_.num_candidates, options_.refine_starts,
                                        options_.refine_max_evaluations};
  // The forecast stored with each proposal comes from the model as fitted, not from the
  // believer's: a believed point leaves the posterior mean where it was but shrinks the
  // variance around it, which is no real knowledge.
  const std::vector<GaussianProcess> fitted_objectives(gps.begin(), gps.begin() + m);
  std::vector<Eigen::VectorXd> taken;  // training and chosen points, for the duplicate check
  for (int r = 0; r < n; ++r) taken.push_back(x.row(r).transpose());
  std::vector<CandidatePoint> batch;
  for (int q = 0; q < count; ++q) {
    AcquisitionMaximum chosen = MaximizeAcquisition(acquisition, vars, anchors, search, rng_);
    if (!std::isfinite(chosen.value)) {
      chosen = MaximizeAcquisition(exploration, vars, anchors, search, rng_);
    }
    Eigen::VectorXd u = chosen.u;
    std::vector<double> point = FromUnit(vars, u);
    const bool duplicate = std::any_of(taken.begin(), taken.end(), [&](const Eigen::VectorXd& t) {
      return (t - u).cwiseAbs().maxCoeff() < 1e-12;
    });
    if (duplicate) {  // only when discrete variables leave nothing new nearby: explore
      point = RandomPoint(vars, rng_);
      u = ToUnit(vars, point);
    }
    taken.push_back(u);
    Prediction forecast;
    for (const GaussianProcess& gp : fitted_objectives) {
      const GpPrediction p = gp.Predict(u);
      forecast.mean.push_back(p.mean);
      forecast.sd.push_back(std::sqrt(p.variance));
    }
    batch.push_back(CandidatePoint{next_id_++, generation_, 0, std::move(point), std::move(forecast)});
    if (q + 1 == count) break;
    // Kriging believer: every GP takes its own posterior mean at u as an observation.
    std::vector<double> believed(outputs);
    bool believed_feasible = true;
    for (int k = 0; k < outputs; ++k) {
      believed[k] = gps[k].Predict(u).mean;
      if (k >= m && believed[k] > 0.0) believed_feasible = false;
    }
    for (int k = 0; k < outputs; ++k) gps[k].AddPoint(u, believed[k]);
    // The batch stays in feasibility mode if it started there: there is no reference point.
    if (believed_feasible && has_feasible) {
      if (m == 1) {
        best = std::min(best, believed[0]);
      } else {
        front.emplace_back(believed.begin(), believed.begin() + m);
        front = NonDominated(front);
      }
    }
  }
  return batch;
}

absl::Status BayesianOptimizer::Tell(const std::vector<PointResult>& results) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<const PointResult*> matched,
                          MatchResults(pending_, results, problem_));
  for (size_t i = 0; i < pending_.size(); ++i) {
    observations_.push_back(MakeIndividual(pending_[i], *matched[i]));
  }
  pending_.clear();
  ++generation_;
  return absl::OkStatus();
}

std::vector<FrontMember> BayesianOptimizer::Front() const {
  std::vector<Individual> feasible;
  for (const Individual& o : observations_) {
    if (Feasible(o)) feasible.push_back(o);
  }
  std::vector<FrontMember> front;
  if (feasible.empty()) return front;
  if (problem_.num_objectives == 1) {
    const Individual* b = &feasible.front();
    for (const Individual& o : feasible) {
      if (o.objectives[0] < b->objectives[0]) b = &o;
    }
    front.push_back(FrontMember{b->id, b->x, b->objectives, b->violations});
    return front;
  }
  return NonDominatedFront(feasible);
}

std::string BayesianOptimizer::Checkpoint() const {
  json thetas = json::array();
  for (const Eigen::VectorXd& t : thetas_) {
    thetas.push_back(DoublesToJson(std::vector<double>(t.data(), t.data() + t.size())));
  }
  json prior = json::array();
  for (const Individual& p : prior_) prior.push_back(IndividualToJson(p));
  json observations = json::array();
  for (const Individual& o : observations_) observations.push_back(IndividualToJson(o));
  json pending = json::array();
  for (const CandidatePoint& c : pending_) pending.push_back(CandidateToJson(c));
  const json state{{"format", kFormat},
                   {"options", options_.ToJson()},
                   {"problem", ProblemToJson(problem_)},
                   {"generation", generation_},
                   {"next_id", next_id_},
                   {"asks_since_fit", asks_since_fit_},
                   {"rng", rng_.StateToHex()},
                   {"thetas", thetas},
                   {"prior", prior},
                   {"observations", observations},
                   {"pending", pending}};
  return state.dump();
}

absl::Status BayesianOptimizer::Restore(const std::string& bytes) {
  return RestoreGuard([&]() -> absl::Status {
    const json state = json::parse(bytes);
    SPRUNG_ASSIGN_OR_RETURN(Random::State rng,
                            CheckCheckpointHeader(state, kFormat, options_.ToJson(), problem_));
    const int outputs = problem_.num_objectives + problem_.num_constraints;
    const int size = NumHyperparameters(static_cast<int>(problem_.variables.size()));
    std::vector<Eigen::VectorXd> thetas;
    for (const json& t : state.at("thetas")) {
      const std::vector<double> v = DoublesFromJson(t);
      if (static_cast<int>(v.size()) != size) {
        return absl::InvalidArgumentError("checkpoint has hyperparameters of the wrong size");
      }
      thetas.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), size));
    }
    if (!thetas.empty() && static_cast<int>(thetas.size()) != outputs) {
      return absl::InvalidArgumentError("checkpoint has the wrong number of hyperparameter sets");
    }
    std::vector<Individual> prior;
    for (const json& p : state.at("prior")) prior.push_back(IndividualFromJson(p));
    std::vector<Individual> observations;
    for (const json& o : state.at("observations")) observations.push_back(IndividualFromJson(o));
    std::vector<CandidatePoint> pending;
    for (const json& c : state.at("pending")) pending.push_back(CandidateFromJson(c));
    // Everything parsed: commit, so a bad checkpoint leaves this instance untouched.
    generation_ = state.at("generation").get<int>();
    next_id_ = state.at("next_id").get<int64_t>();
    asks_since_fit_ = state.at("asks_since_fit").get<int>();
    rng_.set_state(rng);
    thetas_ = std::move(thetas);
    prior_ = std::move(prior);
    observations_ = std::move(observations);
    pending_ = std::move(pending);
    return absl::OkStatus();
  });
}

}  // namespace sprung::coordinator
