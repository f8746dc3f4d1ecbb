// BuildSearch: an NSGA-II, MIGA or Bayesian search study's algorithm and budget.
#include <algorithm>
#include <string>

#include "absl/strings/str_replace.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/factory/factory.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"

namespace sprung::coordinator {
namespace {

// Beyond this budget a population method is the better tool: the GPs are capped at
// max_gp_points anyway, and every Ask costs tens of milliseconds or more.
constexpr int64_t kMaxBayesianEvaluations = 10'000;

// A design given by name as x in the spec's variable order: every variable once, within its
// bounds, and no other name.
absl::StatusOr<std::vector<double>> DesignFromValues(
    const v1::StudySpec& spec, const google::protobuf::Map<std::string, double>& values,
    const std::string& field) {
  std::vector<double> x;
  for (const auto& v : spec.variables()) {
    const auto it = values.find(v.name());
    if (it == values.end()) return FieldError(field, absl::StrCat("no value for '", v.name(), "'"));
    if (!(it->second >= v.lower() && it->second <= v.upper())) {
      return FieldError(field, absl::StrCat(v.name(), " = ", it->second, " is outside [",
                                            v.lower(), ", ", v.upper(), "]"));
    }
    x.push_back(it->second);
  }
  if (static_cast<int>(values.size()) != spec.variables_size()) {
    for (const auto& [name, value] : values) {
      const bool known = std::any_of(spec.variables().begin(), spec.variables().end(),
                                     [&](const auto& v) { return v.name() == name; });
      if (!known) return FieldError(field, absl::StrCat("'", name, "' is not a variable"));
    }
  }
  return x;
}

absl::StatusOr<BayesianOptions> BayesianFromSpec(const v1::StudySpec& spec,
                                                 const SpecLimits& limits) {
  const v1::BayesianOptions& o = spec.algorithm().bayesian();
  BayesianOptions opt;
  if (o.has_evaluations()) opt.max_evaluations = o.evaluations();
  if (spec.max_evaluations() > 0) {
    opt.max_evaluations = static_cast<int>(std::min<int64_t>(opt.max_evaluations,
                                                             spec.max_evaluations()));
  }
  if (o.has_batch_size()) opt.batch_size = o.batch_size();
  if (o.has_initial_points()) opt.initial_points = o.initial_points();
  if (o.has_max_gp_points()) opt.max_gp_points = o.max_gp_points();
  if (o.has_refit_interval()) opt.refit_interval = o.refit_interval();
  if (o.has_hyper_starts()) opt.hyper_starts = o.hyper_starts();
  if (o.has_num_candidates()) opt.num_candidates = o.num_candidates();
  if (o.has_refine_starts()) opt.refine_starts = o.refine_starts();
  if (o.has_mc_samples()) opt.mc_samples = o.mc_samples();
  if (o.enqueue_size() > opt.max_evaluations) {
    return FieldError("algorithm.bayesian.enqueue",
                      absl::StrCat(o.enqueue_size(), " designs, more than the budget of ",
                                   opt.max_evaluations, " evaluations"));
  }
  for (int i = 0; i < o.enqueue_size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(
        std::vector<double> x,
        DesignFromValues(spec, o.enqueue(i).values(),
                         absl::StrCat("algorithm.bayesian.enqueue[", i, "].values")));
    opt.enqueue.push_back(std::move(x));
  }
  opt.seed = spec.seed();
  if (spec.objectives_size() > 3) {
    return FieldError("objectives", absl::StrCat(spec.objectives_size(),
                                                 " objectives; Bayesian optimisation takes 1 to 3"));
  }
  // Each cost knob's ceiling keeps one Ask within memory and minutes (docs/studies.md).
  const struct {
    const char* field;
    int64_t value, most;
  } caps[] = {{"evaluations", opt.max_evaluations, kMaxBayesianEvaluations},
              {"initial_points", opt.initial_points.value_or(0), kMaxBayesianEvaluations},
              {"max_gp_points", opt.max_gp_points, 5000},
              {"hyper_starts", opt.hyper_starts, 100},
              {"num_candidates", opt.num_candidates, 100000},
              {"refine_starts", opt.refine_starts, 100},
              {"mc_samples", opt.mc_samples, 10000}};
  for (const auto& cap : caps) {
    if (cap.value > cap.most) {
      return FieldError(absl::StrCat("algorithm.bayesian.", cap.field),
                        absl::StrCat(cap.value, " is over the limit of ", cap.most));
    }
  }
  if (opt.batch_size > limits.max_batch_size) {
    return FieldError("algorithm.bayesian.batch_size",
                      absl::StrCat(opt.batch_size, " is over the limit of ",
                                   limits.max_batch_size));
  }
  // BayesianOptions names its fields as the C++ struct does; the spec's differ for two.
  absl::Status s = opt.Validate();
  if (!s.ok()) {
    std::string message(s.message());
    absl::StrReplaceAll({{"BayesianOptions.max_evaluations", "algorithm.bayesian.evaluations"},
                         {"BayesianOptions.", "algorithm.bayesian."}},
                        &message);
    return absl::InvalidArgumentError(message);
  }
  return opt;
}

}  // namespace

absl::Status BuildSearch(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan) {
  const uint64_t seed = spec.seed();
  AlgorithmOptions options;
  const bool use_nsga2 = spec.algorithm().has_nsga2() ||
                         (!spec.algorithm().has_miga() && !spec.algorithm().has_bayesian() &&
                          spec.objectives_size() > 1);
  if (spec.algorithm().has_bayesian()) {
    SPRUNG_ASSIGN_OR_RETURN(options.bayesian, BayesianFromSpec(spec, limits));
    plan->evaluations_total = options.bayesian.max_evaluations;
    options.name = "bayesian";
    const auto& ids = spec.algorithm().bayesian().warm_start();
    plan->kind = SearchDef{std::vector<std::string>(ids.begin(), ids.end())};
  } else if (use_nsga2) {
    const v1::Nsga2Options& o = spec.algorithm().nsga2();
    Nsga2Options opt;
    if (o.has_population_size()) opt.population_size = o.population_size();
    if (o.has_generations()) opt.generations = o.generations();
    if (o.has_crossover_probability()) opt.crossover_probability = o.crossover_probability();
    if (o.has_eta_c()) opt.crossover_eta = o.eta_c();
    if (o.has_mutation_probability()) opt.mutation_probability = o.mutation_probability();
    if (o.has_eta_m()) opt.mutation_eta = o.eta_m();
    if (o.has_islands()) opt.num_islands = o.islands();
    if (o.has_migration_interval()) opt.migration_interval = o.migration_interval();
    if (o.has_migrants()) opt.migrants = o.migrants();
    opt.seed = seed;
    absl::Status s = opt.Validate();
    if (!s.ok()) return WithPrefix(s, "algorithm.nsga2.");
    if (opt.population_size > limits.max_population) {
      return FieldError("algorithm.nsga2.population_size", "over the limit");
    }
    const int64_t per_gen = int64_t{opt.population_size} * opt.num_islands;
    plan->evaluations_total =
        WholeGenerations(per_gen * opt.generations, per_gen, spec.max_evaluations());
    options.name = "nsga2";
    options.nsga2 = opt;
  } else {
    SPRUNG_ASSIGN_OR_RETURN(MigaOptions opt,
                            MigaFromSpec(spec.algorithm().miga(), "algorithm.miga.", spec, *plan));
    const int64_t per_gen = int64_t{opt.subpopulation_size} * opt.num_islands;
    if (per_gen > limits.max_population) {
      return FieldError("algorithm.miga", "islands * subpopulation_size over the limit");
    }
    plan->evaluations_total =
        WholeGenerations(per_gen * opt.generations, per_gen, spec.max_evaluations());
    options.name = "miga";
    options.miga = opt;
  }
  plan->make_algorithm = [problem = plan->problem, options] {
    return CreateAlgorithm(problem, options);
  };
  if (plan->evaluations_total <= 0) {
    return FieldError("max_evaluations",
                      absl::StrCat(spec.max_evaluations(), " is less than one generation"));
  }
  // The budget limit holds whether it is given or implied by the generations.
  if (plan->evaluations_total > limits.max_evaluations) {
    return FieldError(
        absl::StrCat("algorithm.", options.name,
                     options.name == "bayesian" ? ".evaluations" : ".generations"),
        absl::StrCat("imply ", plan->evaluations_total, " evaluations, over the limit of ",
                     limits.max_evaluations, " (lower them or set max_evaluations)"));
  }
  // Build one now so problems the options cannot see (population vs. variables) show here.
  auto probe = plan->make_algorithm();
  if (!probe.ok()) return WithPrefix(probe.status(), "algorithm: ");
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
