// How a candidate's metrics become what its algorithm is told: every objective through the
// study's ObjectiveScaling, every constraint as its violation, max(0, value - bound) for <= and
// max(0, bound - value) for >=. Every objective and constraint must be a finite metric, else
// the point counts as failed. The one place that rule is written: the driver scores fresh
// evaluations with it, the warm start (warm_start.h) stored ones.
#ifndef SPRUNG_COORDINATOR_STUDY_SCORING_H_
#define SPRUNG_COORDINATOR_STUDY_SCORING_H_

#include <map>
#include <string>
#include <vector>

#include "coordinator/algorithms/algorithm.h"
#include "coordinator/study/objective_scaling.h"
#include "coordinator/study/study_plan.h"

namespace sprung::coordinator {

struct Scored {
  PointResult result;               // id unset; ok false when a value is missing or not finite
  std::vector<double> objectives;   // raw values, as stored; empty when failed
  std::vector<double> constraints;  // raw values, as stored; empty when failed
  std::string error;                // why it failed ("objective comfort is not finite")
};

Scored ScoreMetrics(const StudyPlan& plan, const ObjectiveScaling& scaling,
                    const std::map<std::string, double>& metrics);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_SCORING_H_
