// BuildIdentificationPlan: an identification study's spec, validated whole before anything is
// stored (docs/identification.md, "Running through the coordinator").
#include "common/field_error.h"
#include "common/status_macros.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/spec_proto.h"
#include "coordinator/identification/simulation.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"

namespace sprung::coordinator {

absl::StatusOr<std::unique_ptr<StudyPlan>> BuildIdentificationPlan(const v1::StudySpec& spec,
                                                                   const std::string& study_id,
                                                                   const SpecLimits& limits) {
  // What a search study takes from StudySpec, an identification study takes from its own spec.
  const std::pair<const char*, bool> unused[] = {
      {"model", spec.has_model()},
      {"variables", spec.variables_size() > 0},
      {"scenarios", spec.scenarios_size() > 0},
      {"objectives", spec.objectives_size() > 0},
      {"constraints", spec.constraints_size() > 0},
      {"metrics", spec.metrics_size() > 0},
      {"validation", spec.has_validation()},
      {"hypervolume_reference", spec.hypervolume_reference_size() > 0},
      {"max_evaluations", spec.max_evaluations() != 0},
      {"batch_size", spec.batch_size() != 0},
      {"seed", spec.seed() != 0},
  };
  for (const auto& [field, set] : unused) {
    if (set) {
      return FieldError(field,
                        "an identification study takes it from algorithm.identification "
                        "(model, records, parameters, budget); leave it empty");
    }
  }
  const v1::IdentificationSpec& is = spec.algorithm().identification();
  const std::string prefix = "algorithm.identification.";
  for (int i = 0; i < is.records_size(); ++i) {
    if (!is.records(i).csv().empty()) {
      return FieldError(absl::StrCat(prefix, "records[", i, "].csv"),
                        "the coordinator reads no client files; send the record's time and columns "
                        "inline (sprung identify --coordinator does)");
    }
  }
  absl::StatusOr<identification::IdentificationProblem> problem =
      identification::ProblemFromSpec(is, "");
  if (!problem.ok()) return WithPrefix(problem.status(), prefix);
  if (absl::Status s = identification::ValidateProblem(*problem); !s.ok()) {
    return WithPrefix(s, prefix);
  }
  // A model that does not prepare with the records fails here, not in the first evaluation.
  absl::StatusOr<std::unique_ptr<identification::Simulation>> simulation =
      identification::Simulation::Create(*problem, {problem->model, problem->parameters});
  if (!simulation.ok()) return WithPrefix(simulation.status(), prefix);

  auto plan = std::make_unique<StudyPlan>();
  plan->study_id = study_id;
  plan->batch_size = problem->budget.batch_size;
  plan->evaluations_total = identification::EstimatedEvaluations(*problem);
  if (plan->evaluations_total > limits.max_evaluations) {
    return FieldError(prefix + "budget",
                      absl::StrCat("implies up to ", plan->evaluations_total,
                                   " evaluations, over the limit of ", limits.max_evaluations));
  }
  plan->kind = IdentificationDef{
      std::make_shared<const identification::IdentificationProblem>(*std::move(problem))};
  return plan;
}

}  // namespace sprung::coordinator
