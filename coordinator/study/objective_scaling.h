// How a study's objective values map to the values its algorithm minimises: a maximised
// objective is negated and, when the spec asks, divided by the magnitude of the nominal
// design's value (Kaldas et al.'s normalisation q_i = qbar_i / qn_i, docs/references.md, 000).
// Values in stored evaluations are raw; fronts, hypervolumes and fitness are in the
// algorithm's space. The one place that rule is written.
#ifndef SPRUNG_COORDINATOR_STUDY_OBJECTIVE_SCALING_H_
#define SPRUNG_COORDINATOR_STUDY_OBJECTIVE_SCALING_H_

#include <cstddef>
#include <vector>

#include "coordinator/study/study_plan.h"

namespace sprung::coordinator {

class ObjectiveScaling {
 public:
  ObjectiveScaling() = default;
  // `nominal`: per objective, the nominal design's raw value (missing entries count as 1;
  // only normalised objectives use theirs).
  ObjectiveScaling(const std::vector<ObjectiveDef>& objectives, std::vector<double> nominal);

  // REQUIRES: i < the number of objectives.
  double ToAlgorithm(size_t i, double raw) const;
  double ToRaw(size_t i, double algorithm_value) const;
  // A spread (a standard deviation) in the algorithm's space, in raw units: the map is
  // linear, so only the normalisation's scale applies.
  double SpreadToRaw(size_t i, double algorithm_spread) const;

 private:
  struct Rule {
    bool maximize = false;
    bool normalize = false;
    double nominal = 1.0;
  };
  std::vector<Rule> rules_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_OBJECTIVE_SCALING_H_
