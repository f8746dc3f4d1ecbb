// FixedDesignAlgorithm: evaluates a list of points given up front (the runs of a designed
// experiment, the candidates of a sweep) as an Algorithm, so the study runner dispatches,
// stores, checkpoints and resumes them like any search. Point i gets evaluation id i; the
// points are asked `per_generation` at a time so a long design commits as it goes. The front
// is the non-dominated set of the feasible points evaluated so far (for one objective, the
// best; ties to the lower id).
#ifndef SPRUNG_COORDINATOR_STUDY_FIXED_DESIGN_ALGORITHM_H_
#define SPRUNG_COORDINATOR_STUDY_FIXED_DESIGN_ALGORITHM_H_

#include <map>
#include <string>
#include <vector>

#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

struct FixedPoint {
  std::vector<double> x;  // one value per Problem variable
  int group = 0;          // stored as the evaluation's island: DOE block - 1, sweep axis
};

class FixedDesignAlgorithm final : public Algorithm {
 public:
  // REQUIRES: per_generation >= 1; every x has problem.variables.size() values.
  FixedDesignAlgorithm(Problem problem, std::vector<FixedPoint> points, int per_generation);

  std::vector<CandidatePoint> Ask() override;
  absl::Status Tell(const std::vector<PointResult>& results) override;
  bool Done() const override { return next_ >= static_cast<int64_t>(points_.size()); }
  int Generation() const override { return generation_; }
  std::vector<FrontMember> Front() const override;
  std::string Checkpoint() const override;
  absl::Status Restore(const std::string& state) override;

 private:
  Problem problem_;
  std::vector<FixedPoint> points_;
  int per_generation_;
  int64_t next_ = 0;   // first point not yet told
  int generation_ = 0;
  std::vector<CandidatePoint> asked_;
  std::map<int64_t, PointResult> told_;  // successful results, for the front
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_FIXED_DESIGN_ALGORITHM_H_
