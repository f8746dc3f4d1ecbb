// BuildSearch: an NSGA-II or MIGA search study's algorithm and budget.
#include "common/status_macros.h"
#include "coordinator/algorithms/factory/factory.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"

namespace sprung::coordinator {

absl::Status BuildSearch(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan) {
  const uint64_t seed = spec.seed();
  AlgorithmOptions options;
  const bool use_nsga2 = spec.algorithm().has_nsga2() ||
                         (!spec.algorithm().has_miga() && spec.objectives_size() > 1);
  if (use_nsga2) {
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
        absl::StrCat("algorithm.", options.name, ".generations"),
        absl::StrCat("imply ", plan->evaluations_total, " evaluations, over the limit of ",
                     limits.max_evaluations, " (lower them or set max_evaluations)"));
  }
  // Build one now so problems the options cannot see (population vs. variables) show here.
  auto probe = plan->make_algorithm();
  if (!probe.ok()) return WithPrefix(probe.status(), "algorithm: ");
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
