#include "coordinator/analysis/topsis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::analysis {
namespace {

absl::Status CheckMatrix(const Matrix& matrix, const std::vector<TopsisCriterion>& criteria) {
  if (criteria.empty()) return absl::InvalidArgumentError("criteria: none given");
  std::set<std::string> seen;
  for (const TopsisCriterion& criterion : criteria) {
    if (criterion.name.empty()) return absl::InvalidArgumentError("criteria: a name is empty");
    if (!seen.insert(criterion.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("criteria: ", criterion.name, " is given twice"));
    }
  }
  if (matrix.empty()) return absl::InvalidArgumentError("matrix: no alternatives");
  const std::size_t n = criteria.size();
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    if (matrix[i].size() != n) {
      return absl::InvalidArgumentError(absl::StrCat(
          "matrix: row ", i + 1, " has ", matrix[i].size(), " values for ", n, " criteria"));
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (!std::isfinite(matrix[i][j])) {
        return absl::InvalidArgumentError(absl::StrCat("criterion ", criteria[j].name, ": row ",
                                                       i + 1, " is not a finite number"));
      }
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<double>> GivenWeights(const std::vector<TopsisCriterion>& criteria) {
  std::vector<double> weights;
  double total = 0.0;
  for (const TopsisCriterion& criterion : criteria) {
    if (!std::isfinite(criterion.weight) || criterion.weight < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("criterion ", criterion.name, ": weight must be finite and >= 0"));
    }
    weights.push_back(criterion.weight);
    total += criterion.weight;
  }
  if (!(total > 0)) return absl::InvalidArgumentError("criteria: every weight is zero");
  for (double& w : weights) w /= total;
  return weights;
}

}  // namespace

absl::Status TopsisOptions::Validate(int num_criteria) const {
  if (weighting != TopsisWeighting::kAhp) {
    if (!ahp_pairwise.empty()) {
      return absl::InvalidArgumentError("ahp_pairwise: given but weighting is not AHP");
    }
    return absl::OkStatus();
  }
  if (static_cast<int>(ahp_pairwise.size()) != num_criteria) {
    return absl::InvalidArgumentError(absl::StrCat("ahp_pairwise: ", ahp_pairwise.size(),
                                                   " rows for ", num_criteria, " criteria"));
  }
  return absl::OkStatus();
}

absl::StatusOr<TopsisResult> Topsis(const Matrix& matrix,
                                    const std::vector<TopsisCriterion>& criteria,
                                    const TopsisOptions& options) {
  SPRUNG_RETURN_IF_ERROR(CheckMatrix(matrix, criteria));
  const std::size_t m = matrix.size();
  const std::size_t n = criteria.size();
  SPRUNG_RETURN_IF_ERROR(options.Validate(static_cast<int>(n)));

  TopsisResult result;
  std::vector<std::string> names;
  for (const TopsisCriterion& criterion : criteria) names.push_back(criterion.name);

  // Column norms first: an all-zero column cannot be normalised, whatever the weighting.
  std::vector<double> norm(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < m; ++i) norm[j] += matrix[i][j] * matrix[i][j];
    norm[j] = std::sqrt(norm[j]);
    if (norm[j] == 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("criterion ", names[j], ": every value is zero"));
    }
  }

  switch (options.weighting) {
    case TopsisWeighting::kEqual:
      result.weights.assign(n, 1.0 / n);
      break;
    case TopsisWeighting::kGiven: {
      SPRUNG_ASSIGN_OR_RETURN(result.weights, GivenWeights(criteria));
      break;
    }
    case TopsisWeighting::kEntropy: {
      SPRUNG_ASSIGN_OR_RETURN(result.weights, EntropyWeights(matrix, names));
      break;
    }
    case TopsisWeighting::kAhp: {
      SPRUNG_ASSIGN_OR_RETURN(AhpResult ahp, AhpWeights(options.ahp_pairwise));
      if (!ahp.consistent()) {
        result.warnings.push_back(absl::StrCat("AHP consistency ratio ", ahp.consistency_ratio,
                                               " exceeds 0.1: revise the pairwise judgements"));
      }
      result.weights = ahp.weights;
      result.ahp = std::move(ahp);
      break;
    }
  }

  result.normalised.assign(m, std::vector<double>(n));
  result.weighted.assign(m, std::vector<double>(n));
  result.ideal.resize(n);
  result.anti_ideal.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < m; ++i) {
      result.normalised[i][j] = matrix[i][j] / norm[j];
      result.weighted[i][j] = result.weights[j] * result.normalised[i][j];
      lo = std::min(lo, result.weighted[i][j]);
      hi = std::max(hi, result.weighted[i][j]);
    }
    const bool benefit = criteria[j].sense == CriterionSense::kBenefit;
    result.ideal[j] = benefit ? hi : lo;
    result.anti_ideal[j] = benefit ? lo : hi;
  }

  for (std::size_t i = 0; i < m; ++i) {
    double plus = 0.0, minus = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      plus += std::pow(result.weighted[i][j] - result.ideal[j], 2);
      minus += std::pow(result.weighted[i][j] - result.anti_ideal[j], 2);
    }
    plus = std::sqrt(plus);
    minus = std::sqrt(minus);
    result.distance_to_ideal.push_back(plus);
    result.distance_to_anti_ideal.push_back(minus);
    // Both distances vanish only when ideal and anti-ideal coincide (every weighted column
    // constant): every alternative is then equally good, and 0.5 says so without a NaN.
    result.closeness.push_back(plus + minus > 0 ? minus / (plus + minus) : 0.5);
  }
  if (std::all_of(result.distance_to_ideal.begin(), result.distance_to_ideal.end(),
                  [](double d) { return d == 0; })) {
    result.warnings.push_back("every alternative is at the ideal point: nothing to rank");
  }

  result.order.resize(m);
  std::iota(result.order.begin(), result.order.end(), 0);
  std::stable_sort(result.order.begin(), result.order.end(),
                   [&](int a, int b) { return result.closeness[a] > result.closeness[b]; });
  result.rank.resize(m);
  for (std::size_t k = 0; k < m; ++k) result.rank[result.order[k]] = static_cast<int>(k) + 1;
  return result;
}

}  // namespace sprung::analysis
