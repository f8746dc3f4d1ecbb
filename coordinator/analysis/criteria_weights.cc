#include "coordinator/analysis/criteria_weights.h"

#include <cmath>
#include <cstddef>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::analysis {
namespace {

std::string NameOf(const std::vector<std::string>& names, std::size_t j) {
  return j < names.size() ? names[j] : absl::StrCat("#", j + 1);
}

}  // namespace

absl::StatusOr<std::vector<double>> EntropyWeights(const Matrix& matrix,
                                                   const std::vector<std::string>& names) {
  const std::size_t m = matrix.size();
  if (m < 2) return absl::InvalidArgumentError("entropy weights need at least 2 alternatives");
  const std::size_t n = matrix[0].size();
  std::vector<double> divergence(n, 0.0);
  double total = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    double sum = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      if (matrix[i].size() != n) {
        return absl::InvalidArgumentError(
            absl::StrCat("row ", i + 1, " has ", matrix[i].size(), " values, expected ", n));
      }
      const double x = matrix[i][j];
      if (!std::isfinite(x) || x < 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("criterion ", NameOf(names, j),
                         ": entropy weights need finite values >= 0, row ", i + 1, " has ", x));
      }
      sum += x;
    }
    if (sum == 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("criterion ", NameOf(names, j), ": every value is zero"));
    }
    double entropy = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const double p = matrix[i][j] / sum;
      if (p > 0) entropy -= p * std::log(p);
    }
    entropy /= std::log(static_cast<double>(m));
    // Rounding can push a constant column's entropy a hair above 1.
    divergence[j] = std::max(0.0, 1.0 - entropy);
    total += divergence[j];
  }
  if (!(total > 0.0)) {
    return absl::InvalidArgumentError(
        "entropy weights are undefined: every criterion is constant across the alternatives");
  }
  for (double& d : divergence) d /= total;
  return divergence;
}

double SaatyRandomIndex(int n) {
  // Saaty (1980), Table 1.3; the mean CI of random reciprocal matrices of order n.
  static constexpr double kRandomIndex[] = {0.0,  0.0,  0.58, 0.90, 1.12,
                                            1.24, 1.32, 1.41, 1.45, 1.49};
  SPRUNG_CHECK(n >= 1 && n <= 10);
  return kRandomIndex[n - 1];
}

absl::StatusOr<AhpResult> AhpWeights(const Matrix& a) {
  const std::size_t n = a.size();
  if (n == 0 || n > 10) {
    return absl::InvalidArgumentError(
        absl::StrCat("ahp: the pairwise matrix has ", n, " rows; 1 to 10 are supported"));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i].size() != n) {
      return absl::InvalidArgumentError(
          absl::StrCat("ahp: row ", i + 1, " has ", a[i].size(), " entries, expected ", n));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double x = a[i][j];
      if (!std::isfinite(x) || x <= 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("ahp: entry (", i + 1, ",", j + 1, ") must be finite and > 0"));
      }
      if (i == j && x != 1.0) {
        return absl::InvalidArgumentError(
            absl::StrCat("ahp: diagonal entry (", i + 1, ",", i + 1, ") must be 1"));
      }
      if (std::abs(a[j][i] * x - 1.0) > 1e-6) {
        return absl::InvalidArgumentError(absl::StrCat(
            "ahp: entry (", j + 1, ",", i + 1, ") must be 1 / entry (", i + 1, ",", j + 1, ")"));
      }
    }
  }
  // Power iteration from the uniform vector, normalised to sum 1 each step. For a positive
  // matrix it converges to the Perron vector; 1e-15 in the sup norm is below anything an
  // analyst would read, and the iteration cap only guards against pathological inputs.
  std::vector<double> w(n, 1.0 / n), next(n);
  for (int iteration = 0; iteration < 10000; ++iteration) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = 0.0;
      for (std::size_t j = 0; j < n; ++j) next[i] += a[i][j] * w[j];
      sum += next[i];
    }
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] /= sum;
      change = std::max(change, std::abs(next[i] - w[i]));
    }
    w.swap(next);
    if (change < 1e-15) break;
  }
  AhpResult result;
  // lambda_max as the mean of (A w)_i / w_i, which is exact at the eigenvector and averages
  // out the last rounding otherwise.
  double lambda = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double aw = 0.0;
    for (std::size_t j = 0; j < n; ++j) aw += a[i][j] * w[j];
    lambda += aw / w[i];
  }
  result.lambda_max = lambda / n;
  result.weights = std::move(w);
  result.random_index = SaatyRandomIndex(static_cast<int>(n));
  if (n > 2) {
    result.consistency_index = (result.lambda_max - n) / (n - 1.0);
    result.consistency_ratio = result.consistency_index / result.random_index;
  }
  return result;
}

}  // namespace sprung::analysis
