// TOPSIS decisions over a study's designs (docs/references.md, 004): asked in a sweep or
// validation spec, or later through Decide on a stored study. A decision's criteria name the
// study's objectives, constraints, metrics or variables; PlanNames lists them, cheaply from the
// spec alone for Decide (no model compiled, nothing simulated). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_PLAN_DECISION_H_
#define SPRUNG_COORDINATOR_SERVICE_PLAN_DECISION_H_

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/study/study_plan.h"
#include "sprung/v1/studies.pb.h"

namespace sprung::coordinator {

struct PlanNames {
  // Objectives', constraints' and metrics' names (the metric keys), and the design variables'.
  std::set<std::string> criteria;
  // A sweep study's axis parameters, in axis order; unset for any other kind.
  std::optional<std::vector<std::string>> sweep_axes;

  bool operator==(const PlanNames&) const = default;
};

// The names of a study of `spec` as BuildStudyPlan would plan it, read from the spec alone.
// REQUIRES: `spec` was accepted by BuildStudyPlan (a stored study's spec).
PlanNames NamesOf(const v1::StudySpec& spec);

// The names of `plan` as built so far (its metrics and variables), axes from `spec`.
PlanNames NamesOf(const StudyPlan& plan, const v1::StudySpec& spec);

// A decision whose criteria must be among `names`. `field` prefixes every error.
absl::StatusOr<DecisionDef> BuildDecision(const v1::DecisionSpec& decision,
                                          const std::string& field, const PlanNames& names);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_PLAN_DECISION_H_
