// TOPSIS (Hwang and Yoon, 1981): ranks alternatives by their relative closeness to the ideal point,
// as the sports car TOPSIS paper (docs/references.md, 004) picks its spring and damper. Vector
// normalisation r_ij = x_ij / sqrt(sum_i x_ij^2), weighted v_ij = w_j r_ij, ideal v+_j = best v_ij
// (max for a benefit criterion, min for a cost), anti-ideal v-_j = worst, Euclidean distances d+_i
// and d-_i, closeness C_i = d-_i / (d+_i + d-_i) in [0, 1], rank 1 for the largest C.
//
//   TopsisOptions options;
//   options.weighting = TopsisWeighting::kEntropy;
//   SPRUNG_ASSIGN_OR_RETURN(TopsisResult result, Topsis(matrix, criteria, options));
//   int best = result.order[0];
//
// Pure function; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_TOPSIS_H_
#define SPRUNG_COORDINATOR_ANALYSIS_TOPSIS_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/analysis/criteria_weights.h"

namespace sprung::analysis {

enum class CriterionSense { kBenefit, kCost };  // larger is better / smaller is better

struct TopsisCriterion {
  std::string name;
  CriterionSense sense = CriterionSense::kCost;
  // Used by TopsisWeighting::kGiven only. >= 0, finite; the weights are normalised to sum 1.
  double weight = 1.0;
};

enum class TopsisWeighting {
  kEqual,    // 1 / n each
  kGiven,    // TopsisCriterion::weight, normalised
  kEntropy,  // Shannon entropy of the decision matrix (the sports car paper's choice)
  kAhp,      // principal eigenvector of TopsisOptions::ahp_pairwise
};

struct TopsisOptions {
  TopsisWeighting weighting = TopsisWeighting::kEqual;
  // n x n pairwise comparisons for kAhp, in criteria order (see AhpWeights).
  Matrix ahp_pairwise;

  // OK, or INVALID_ARGUMENT naming the field: ahp_pairwise must be empty unless weighting is
  // kAhp, and n x n when it is.
  absl::Status Validate(int num_criteria) const;
};

struct TopsisResult {
  std::vector<double> weights;                 // the weights used, summing to 1
  std::optional<AhpResult> ahp;                // set for kAhp
  Matrix normalised;                           // r_ij
  Matrix weighted;                             // v_ij
  std::vector<double> ideal;                   // v+_j
  std::vector<double> anti_ideal;              // v-_j
  std::vector<double> distance_to_ideal;       // d+_i
  std::vector<double> distance_to_anti_ideal;  // d-_i
  std::vector<double> closeness;               // C_i
  std::vector<int> rank;   // rank[i] in 1..m; ties broken by the lower row index
  std::vector<int> order;  // row indices, best first
  // Human-readable caveats (an AHP consistency ratio above 0.1, an alternative that is both
  // ideal and anti-ideal because every criterion is constant).
  std::vector<std::string> warnings;
};

// INVALID_ARGUMENT when the matrix is empty or ragged, its width differs from the number of
// criteria, a criterion name is empty or repeated, a value is not finite or a column is all
// zeros (the message names the criterion), a given weight is negative or non-finite or all
// are zero, or the options are invalid.
absl::StatusOr<TopsisResult> Topsis(const Matrix& matrix,
                                    const std::vector<TopsisCriterion>& criteria,
                                    const TopsisOptions& options);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_TOPSIS_H_
