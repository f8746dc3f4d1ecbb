#include "coordinator/service/plan_common.h"

#include <algorithm>
#include <memory>
#include <utility>

#include "common/text/suggest.h"

namespace sprung::coordinator {
namespace {

constexpr int kFixedPointsPerGeneration = 256;  // a long design commits as it goes

}  // namespace

int64_t WholeGenerations(int64_t total, int64_t per_generation, int64_t budget) {
  if (budget <= 0) return total;
  return std::min(total, budget / per_generation * per_generation);
}

std::string NotAParameterMessage(const std::string& name, const sim::CompiledModel& model) {
  return absl::StrCat("'", name, "' is not a parameter of model ", model.name(), " ",
                      text::KnownNamesHint(name, model.ParameterNames()));
}

const sim::ParameterInfo* FindParameter(const sim::CompiledModel& model, const std::string& name) {
  for (const auto& p : model.parameters()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string MetricName(const sim::MetricSpec& m) {
  if (!m.name.empty()) return m.name;
  return absl::StrCat(m.scenario, m.scenario.empty() ? "" : "/", m.output, "/", m.kind);
}

absl::Status FixedPlan(const v1::StudySpec& spec, const SpecLimits& limits,
                       std::vector<FixedPoint> points, const std::string& field,
                       StudyPlan* plan) {
  const int64_t n = static_cast<int64_t>(points.size());
  if (n > limits.max_evaluations) {
    return FieldError(field, absl::StrCat(n, " runs exceed the limit of ", limits.max_evaluations));
  }
  if (spec.max_evaluations() > 0 && spec.max_evaluations() < n) {
    return FieldError("max_evaluations", absl::StrCat(spec.max_evaluations(), " is fewer than the ",
                                                      n, " runs of ", field));
  }
  plan->evaluations_total = n;
  plan->make_algorithm = [problem = plan->problem, points = std::move(points)]()
      -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    return std::make_unique<FixedDesignAlgorithm>(problem, points, kFixedPointsPerGeneration);
  };
  return absl::OkStatus();
}

absl::StatusOr<MigaOptions> MigaFromSpec(const v1::MigaOptions& o, const std::string& field,
                                         const v1::StudySpec& spec, const StudyPlan& plan) {
  MigaOptions opt;
  if (o.has_islands()) opt.num_islands = o.islands();
  if (o.has_subpopulation_size()) opt.subpopulation_size = o.subpopulation_size();
  if (o.has_generations()) opt.generations = o.generations();
  if (o.has_crossover_rate()) opt.crossover_rate = o.crossover_rate();
  if (o.has_mutation_rate()) opt.mutation_rate = o.mutation_rate();
  if (o.has_migration_rate()) opt.migration_rate = o.migration_rate();
  if (o.has_migration_interval()) opt.migration_interval = o.migration_interval();
  if (o.has_elite_size()) opt.elite_size = o.elite_size();
  if (o.has_relative_tournament_size()) {
    opt.relative_tournament_size = o.relative_tournament_size();
  }
  opt.constraint_handling = o.constraint_handling() == v1::MigaOptions::FEASIBILITY
                                ? ConstraintHandling::kFeasibility
                                : ConstraintHandling::kPenalty;
  if (o.has_penalty_base()) opt.penalty_base = o.penalty_base();
  if (o.has_penalty_multiplier()) opt.penalty_multiplier = o.penalty_multiplier();
  if (o.has_penalty_exponent()) opt.penalty_exponent = o.penalty_exponent();
  if (o.has_gene_size()) opt.gene_size = o.gene_size();
  if (o.has_gray_code()) opt.gray_code = o.gray_code();
  for (const auto& d : plan.objectives) opt.objective_weights.push_back(d.weight);
  for (int i = 0; i < spec.constraints_size(); ++i) {
    const auto& c = spec.constraints(i);
    opt.constraint_weights.push_back(c.has_weight() ? c.weight() : 1.0);
    opt.constraint_scales.push_back(c.has_scale() ? c.scale() : 1.0);
  }
  opt.seed = spec.seed();
  absl::Status s = opt.Validate();
  if (!s.ok()) return WithPrefix(s, field);
  return opt;
}

}  // namespace sprung::coordinator
