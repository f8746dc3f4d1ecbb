// WeightingAlgorithm: Kaldas et al.'s weighting study (docs/references.md, 000) as one
// Algorithm. It runs one inner single-objective optimiser (MIGA) per weight vector, each
// minimising sum_i w_ki q_i, and asks all of them together each generation, so the runner
// sends every weight vector's candidates to the shared workers at once. Inner evaluation i of
// vector k is study evaluation i * K + k (so k = eval_id mod K). The front is each vector's
// best point, in vector order (the table of optima). Checkpoints hold every inner checkpoint.
#ifndef SPRUNG_COORDINATOR_STUDY_WEIGHTING_ALGORITHM_H_
#define SPRUNG_COORDINATOR_STUDY_WEIGHTING_ALGORITHM_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/miga.h"

namespace sprung::coordinator {

class WeightingAlgorithm final : public Algorithm {
 public:
  // One MIGA per weight vector, `base` with objective_weights replaced by the vector.
  // INVALID_ARGUMENT as CreateAlgorithm's, or when there are no weight vectors.
  static absl::StatusOr<std::unique_ptr<WeightingAlgorithm>> Create(
      const Problem& problem, const MigaOptions& base,
      const std::vector<std::vector<double>>& weights);

  std::vector<CandidatePoint> Ask() override;
  absl::Status Tell(const std::vector<PointResult>& results) override;
  bool Done() const override;
  int Generation() const override { return generation_; }
  // Entry k is vector k's best (vectors without a successful evaluation are skipped).
  std::vector<FrontMember> Front() const override;
  std::string Checkpoint() const override;
  absl::Status Restore(const std::string& state) override;

  int num_vectors() const { return static_cast<int>(inner_.size()); }
  // Vector k's best, or nullopt before any success.
  std::optional<FrontMember> Best(int k) const;

 private:
  WeightingAlgorithm() = default;

  std::vector<std::unique_ptr<Algorithm>> inner_;
  std::vector<bool> asked_;  // which inner algorithms the last Ask included
  int generation_ = 0;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_WEIGHTING_ALGORITHM_H_
