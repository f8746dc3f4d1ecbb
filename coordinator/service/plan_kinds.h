// One plan builder per study kind, each in its own file (plan_search.cc, plan_weighting.cc,
// plan_doe.cc, plan_sweep.cc, plan_validation.cc, plan_identification.cc). BuildStudyPlan
// (plan_builder.cc) checks what every kind shares, then calls the kind's builder, which
// validates its part of the spec whole (INVALID_ARGUMENT naming the field, e.g.
// "algorithm.weighting.weights[2].values: 3 weights for 2 objectives") and fills the plan's
// kind (study_kinds.h), make_algorithm and evaluations_total. The builders use only
// plan_common.h and plan_decision.h, never each other or plan_builder.cc. Internal to
// coordinator/service. Pure functions (no simulation); thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_
#define SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/study_plan.h"
#include "sprung/v1/studies.pb.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator {

// NSGA-II, or MIGA (algorithm.miga, or one objective without algorithm.nsga2).
absl::Status BuildSearch(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan);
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

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_PLAN_KINDS_H_
