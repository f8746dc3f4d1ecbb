// Criterion weights for multi-criteria decisions: Shannon entropy of a decision matrix (Shannon
// 1948, as the sports car TOPSIS paper, docs/references.md, 004, uses it) and AHP from a pairwise
// comparison matrix (Saaty, "The Analytic Hierarchy Process", 1980). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_CRITERIA_WEIGHTS_H_
#define SPRUNG_COORDINATOR_ANALYSIS_CRITERIA_WEIGHTS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::analysis {

// Rows are alternatives, columns criteria; every row has the same length.
using Matrix = std::vector<std::vector<double>>;

// Entropy weights: p_ij = x_ij / sum_i x_ij, E_j = -(1 / ln m) sum_i p_ij ln p_ij (0 ln 0 = 0),
// w_j = (1 - E_j) / sum_k (1 - E_k). A criterion whose values are all equal carries no
// information and gets weight 0. `names` name the criteria in messages.
// INVALID_ARGUMENT, naming the criterion, for fewer than 2 alternatives, a negative or
// non-finite value or an all-zero column, and when every criterion is constant.
absl::StatusOr<std::vector<double>> EntropyWeights(const Matrix& matrix,
                                                   const std::vector<std::string>& names);

struct AhpResult {
  std::vector<double> weights;   // principal right eigenvector, summing to 1
  double lambda_max = 0;         // principal eigenvalue (>= n for a positive reciprocal matrix)
  double consistency_index = 0;  // CI = (lambda_max - n) / (n - 1); 0 for n <= 2
  double random_index = 0;       // Saaty's RI for this n
  double consistency_ratio = 0;  // CR = CI / RI; 0 for n <= 2
  // Saaty's rule of thumb: judgements with CR above 0.1 should be revised.
  bool consistent() const { return consistency_ratio <= 0.1; }
};

// AHP weights of an n x n pairwise matrix a_ij = importance of i over j. The eigenvector is
// found by power iteration (a positive matrix has a unique positive Perron vector).
// INVALID_ARGUMENT when the matrix is not square, n is 0 or above 10 (the size of Saaty's
// random-index table), an entry is not finite and positive, the diagonal is not 1, or
// a_ji differs from 1 / a_ij by more than 1e-6 relative; the message names the entry.
absl::StatusOr<AhpResult> AhpWeights(const Matrix& pairwise);

// Saaty's random consistency index for n = 1..10 (0, 0, 0.58, 0.90, 1.12, 1.24, 1.32, 1.41,
// 1.45, 1.49). REQUIRES: 1 <= n <= 10.
double SaatyRandomIndex(int n);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_CRITERIA_WEIGHTS_H_
