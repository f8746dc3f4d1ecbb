#include "cli/topsis_flags.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "common/status_macros.h"
#include "coordinator/analysis/csv_table.h"

namespace sprung::cli {

using analysis::CsvTable;
using analysis::TopsisCriterion;

namespace {

// A pairwise entry: a number or a fraction "1/3", as AHP judgements are usually written.
absl::StatusOr<double> ParseJudgement(const std::string& cell, const std::string& where) {
  const std::vector<std::string> parts = absl::StrSplit(cell, '/');
  double num = 0, den = 1;
  if (parts.size() > 2 || !absl::SimpleAtod(parts[0], &num) ||
      (parts.size() == 2 && !absl::SimpleAtod(parts[1], &den)) || den == 0) {
    return absl::InvalidArgumentError(absl::StrCat(where, ": '", cell, "' is not a number"));
  }
  return num / den;
}

// The AHP file: a square CSV whose header and first column name the criteria, in any order.
absl::StatusOr<analysis::Matrix> ParsePairwise(const std::string& text, const std::string& path,
                                               const std::vector<TopsisCriterion>& criteria) {
  SPRUNG_ASSIGN_OR_RETURN(const CsvTable table, analysis::ParseCsv(text, path));
  const std::size_t n = criteria.size();
  analysis::Matrix matrix(n, std::vector<double>(n, 0.0));
  std::vector<bool> seen(n, false);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& row_name = table.rows[r][0];
    std::size_t i = 0;
    while (i < n && criteria[i].name != row_name) ++i;
    if (i == n) continue;  // a criterion not in this decision
    seen[i] = true;
    for (std::size_t j = 0; j < n; ++j) {
      SPRUNG_ASSIGN_OR_RETURN(const int column, table.Column(criteria[j].name));
      SPRUNG_ASSIGN_OR_RETURN(
          matrix[i][j],
          ParseJudgement(table.rows[r][column],
                         absl::StrCat(path, ":", table.lines[r], ": column ", criteria[j].name)));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!seen[i]) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": no row for criterion ", criteria[i].name));
    }
  }
  return matrix;
}

}  // namespace

absl::StatusOr<TopsisCriterion> ParseCriterion(const std::string& text, bool* weighted) {
  const std::vector<std::string> parts = absl::StrSplit(text, ':');
  TopsisCriterion criterion;
  if (parts.size() < 2 || parts.size() > 3 || parts[0].empty() ||
      (parts[1] != "cost" && parts[1] != "benefit")) {
    return absl::InvalidArgumentError(
        absl::StrCat("--criteria ", text, ": expected name:cost|benefit[:weight]"));
  }
  criterion.name = parts[0];
  criterion.sense =
      parts[1] == "cost" ? analysis::CriterionSense::kCost : analysis::CriterionSense::kBenefit;
  if (parts.size() == 3) {
    if (!absl::SimpleAtod(parts[2], &criterion.weight) || !(criterion.weight >= 0)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--criteria ", text, ": the weight must be a number >= 0"));
    }
    *weighted = true;
  }
  return criterion;
}

absl::StatusOr<TopsisWeights> ParseWeightsFlag(const std::string& weights, bool weighted) {
  TopsisWeights out;
  out.weighting = weighted ? analysis::TopsisWeighting::kGiven : analysis::TopsisWeighting::kEqual;
  if (weights == "equal") {
    out.weighting = analysis::TopsisWeighting::kEqual;
  } else if (weights == "given") {
    out.weighting = analysis::TopsisWeighting::kGiven;
  } else if (weights == "entropy") {
    out.weighting = analysis::TopsisWeighting::kEntropy;
  } else if (weights.rfind("ahp:", 0) == 0 && weights.size() > 4) {
    out.weighting = analysis::TopsisWeighting::kAhp;
    out.ahp_path = weights.substr(4);
  } else if (!weights.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--weights ", weights, ": expected equal, given, entropy or ahp:FILE"));
  }
  return out;
}

absl::StatusOr<analysis::Matrix> LoadPairwise(const std::string& path,
                                              const std::vector<TopsisCriterion>& criteria) {
  SPRUNG_ASSIGN_OR_RETURN(const std::string text, ReadTextFile(path));
  return ParsePairwise(text, path, criteria);
}

}  // namespace sprung::cli
