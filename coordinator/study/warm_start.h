// Warm start (algorithm.bayesian.warm_start, docs/algorithms.md): the stored evaluations of
// earlier studies as prior points for Algorithm::Seed. Each evaluation's x is read by this
// plan's variable names and its result scored from its stored metrics by this plan's
// objectives and constraints (scoring.h), so an earlier study may have had other objectives,
// as long as it recorded these as metrics. Evaluations that miss one of the variables, or
// lie outside this plan's bounds, are left out; stored failures stay failures. Order: studies as listed, then by evaluation id, so a
// resumed study reads the same points (the coordinator accepts only finished studies).
#ifndef SPRUNG_COORDINATOR_STUDY_WARM_START_H_
#define SPRUNG_COORDINATOR_STUDY_WARM_START_H_

#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/study/objective_scaling.h"
#include "coordinator/study/study_plan.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

using PriorPoints = std::vector<std::pair<std::vector<double>, PointResult>>;

// The store's errors pass through (NOT_FOUND for a study that is gone).
absl::StatusOr<PriorPoints> LoadWarmStart(storage::StudyStore& store, const StudyPlan& plan,
                                          const std::vector<std::string>& studies,
                                          const ObjectiveScaling& scaling);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_WARM_START_H_
