// The plan builder's study types beyond search: weighting, DOE and sweep studies, TOPSIS decisions
// and validation scenarios, each validated whole (INVALID_ARGUMENT naming the field, e.g.
// "algorithm.weighting.weights[2].values: 3 weights for 2 objectives") and turned into
// study_kinds.h's plain types. Internal to coordinator/service (plan_builder.cc and the Decide
// handler). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_
#define SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/study_plan.h"
#include "sprung/v1/studies.pb.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator {

// The evaluations an iterative optimiser spends: all `total` when `budget` (max_evaluations) is 0,
// else the fewer of `total` and the whole generations of `per_generation` that fit in `budget` (a
// generation is never cut short).
int64_t WholeGenerations(int64_t total, int64_t per_generation, int64_t budget);

// The same status with `prefix` before its message.
inline absl::Status WithPrefix(const absl::Status& s, const std::string& prefix) {
  return absl::Status(s.code(), absl::StrCat(prefix, s.message()));
}

// MIGA's options from the spec's (field: "algorithm.miga." or the inner optimiser's), with
// the objectives' weights and the constraints' penalty weights and scales.
// "'kss' is not a parameter of model quarter_car (did you mean 'ks'? known: ...)".
std::string NotAParameterMessage(const std::string& name, const sim::CompiledModel& model);

absl::StatusOr<MigaOptions> MigaFromSpec(const v1::MigaOptions& options, const std::string& field,
                                         const v1::StudySpec& spec, const StudyPlan& plan);

// Each fills plan->make_algorithm, evaluations_total and its StudyPlan member.
absl::Status BuildWeighting(const v1::StudySpec& spec, const SpecLimits& limits,
                            const sim::CompiledModel& model, StudyPlan* plan);
absl::Status BuildDoe(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan);
// Also fills plan->problem.variables from the axes.
absl::Status BuildSweep(const v1::StudySpec& spec, const SpecLimits& limits,
                        const sim::CompiledModel& model, StudyPlan* plan);
// Nothing when spec.validation has no scenarios (and nothing else set).
absl::Status BuildValidation(const v1::StudySpec& spec, StudyPlan* plan);

// An identification study: algorithm.identification with records inline (the coordinator
// reads no client files) and StudySpec's own model, variables, goals and budget left empty.
absl::StatusOr<std::unique_ptr<StudyPlan>> BuildIdentificationPlan(const v1::StudySpec& spec,
                                                                   const std::string& study_id,
                                                                   const SpecLimits& limits);

// A decision over the designs of a study planned as `plan` (criteria must be its objectives',
// constraints', metrics' or variables' names). `field` prefixes every error.
absl::StatusOr<DecisionDef> BuildDecision(const v1::DecisionSpec& decision,
                                          const std::string& field, const v1::StudySpec& spec,
                                          const StudyPlan& plan);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_
