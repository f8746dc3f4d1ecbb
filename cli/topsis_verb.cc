// sprung topsis: ranks the alternatives of a CSV decision matrix offline
// (coordinator/analysis/topsis.h). The CSV's header names the criteria; its first column
// names the alternatives. Only the columns named by --criteria enter the decision.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "cli/verbs.h"
#include "common/status_macros.h"
#include "coordinator/analysis/analysis_json.h"
#include "coordinator/analysis/csv_table.h"
#include "coordinator/analysis/topsis.h"

namespace sprung::cli {
namespace {

using analysis::CsvTable;
using analysis::TopsisCriterion;

struct TopsisFlags {
  std::string matrix_path;
  std::vector<std::string> criteria;  // "name:cost|benefit[:weight]"
  std::string weights;                // "", "equal", "given", "entropy", "ahp:FILE"
  bool json = false;
};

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

void PrintTable(const analysis::TopsisResult& result, const std::vector<TopsisCriterion>& criteria,
                const std::vector<std::string>& names, analysis::TopsisWeighting weighting) {
  std::cout << "weights (" << analysis::WeightingName(weighting) << "):";
  for (std::size_t j = 0; j < criteria.size(); ++j) {
    std::cout << absl::StrFormat(" %s=%.4f", criteria[j].name, result.weights[j]);
  }
  std::cout << "\n";
  if (result.ahp) {
    std::cout << absl::StrFormat("AHP: lambda_max %.4f, CI %.4f, RI %.2f, CR %.4f\n",
                                 result.ahp->lambda_max, result.ahp->consistency_index,
                                 result.ahp->random_index, result.ahp->consistency_ratio);
  }
  std::cout << absl::StrFormat("%4s  %-20s %10s %10s %10s\n", "rank", "alternative", "closeness",
                               "d+", "d-");
  for (int i : result.order) {
    std::cout << absl::StrFormat("%4d  %-20s %10.6f %10.6f %10.6f\n", result.rank[i], names[i],
                                 result.closeness[i], result.distance_to_ideal[i],
                                 result.distance_to_anti_ideal[i]);
  }
}

int RunTopsis(const TopsisFlags& flags) {
  constexpr const char* kVerb = "topsis";
  std::vector<TopsisCriterion> criteria;
  bool weighted = false;
  for (const std::string& text : flags.criteria) {
    absl::StatusOr<TopsisCriterion> criterion = ParseCriterion(text, &weighted);
    if (!criterion.ok()) return Fail(kVerb, criterion.status(), kExitUsage);
    criteria.push_back(*criterion);
  }
  analysis::TopsisOptions options;
  options.weighting =
      weighted ? analysis::TopsisWeighting::kGiven : analysis::TopsisWeighting::kEqual;
  std::string ahp_path;
  if (flags.weights == "equal") {
    options.weighting = analysis::TopsisWeighting::kEqual;
  } else if (flags.weights == "given") {
    options.weighting = analysis::TopsisWeighting::kGiven;
  } else if (flags.weights == "entropy") {
    options.weighting = analysis::TopsisWeighting::kEntropy;
  } else if (flags.weights.rfind("ahp:", 0) == 0 && flags.weights.size() > 4) {
    options.weighting = analysis::TopsisWeighting::kAhp;
    ahp_path = flags.weights.substr(4);
  } else if (!flags.weights.empty()) {
    return Fail(kVerb,
                absl::InvalidArgumentError(absl::StrCat(
                    "--weights ", flags.weights, ": expected equal, given, entropy or ahp:FILE")),
                kExitUsage);
  }

  absl::StatusOr<std::string> text = ReadTextFile(flags.matrix_path);
  if (!text.ok()) return Fail(kVerb, text.status(), kExitFailure);
  absl::StatusOr<CsvTable> table = analysis::ParseCsv(*text, flags.matrix_path);
  if (!table.ok()) return Fail(kVerb, table.status(), kExitUsage);
  std::vector<int> columns;
  for (const TopsisCriterion& criterion : criteria) {
    absl::StatusOr<int> column = table->Column(criterion.name);
    if (!column.ok() || *column == 0) {
      return Fail(kVerb,
                  absl::InvalidArgumentError(absl::StrCat("--criteria ", criterion.name, ": ",
                                                          flags.matrix_path,
                                                          " has no such criterion column")),
                  kExitUsage);
    }
    columns.push_back(*column);
  }
  std::vector<std::string> names;
  analysis::Matrix matrix;
  for (int r = 0; r < static_cast<int>(table->rows.size()); ++r) {
    names.push_back(table->rows[r][0]);
    std::vector<double> row;
    for (int column : columns) {
      absl::StatusOr<double> value = table->Number(r, column);
      if (!value.ok()) return Fail(kVerb, value.status(), kExitUsage);
      row.push_back(*value);
    }
    matrix.push_back(std::move(row));
  }
  if (!ahp_path.empty()) {
    absl::StatusOr<std::string> ahp_text = ReadTextFile(ahp_path);
    if (!ahp_text.ok()) return Fail(kVerb, ahp_text.status(), kExitFailure);
    absl::StatusOr<analysis::Matrix> pairwise = ParsePairwise(*ahp_text, ahp_path, criteria);
    if (!pairwise.ok()) return Fail(kVerb, pairwise.status(), kExitUsage);
    options.ahp_pairwise = *std::move(pairwise);
  }

  absl::StatusOr<analysis::TopsisResult> result = analysis::Topsis(matrix, criteria, options);
  if (!result.ok()) return Fail(kVerb, result.status(), kExitUsage);
  for (const std::string& warning : result->warnings) {
    std::cerr << "sprung topsis: warning: " << warning << "\n";
  }
  if (flags.json) {
    std::cout << analysis::TopsisToJson(*result, criteria, names, options.weighting).dump(2)
              << "\n";
  } else {
    PrintTable(*result, criteria, names, options.weighting);
  }
  return kExitOk;
}

}  // namespace

Verb AddTopsisVerb(CLI::App& app) {
  auto flags = std::make_shared<TopsisFlags>();
  CLI::App* command =
      app.add_subcommand("topsis", "rank the alternatives of a CSV decision matrix (TOPSIS)");
  command
      ->add_option("matrix", flags->matrix_path,
                   "CSV: header of criterion names, first column the alternatives")
      ->required();
  command
      ->add_option("--criteria", flags->criteria,
                   "name:cost|benefit[:weight] per criterion (weights imply --weights given)")
      ->required();
  command->add_option("--weights", flags->weights, "equal | given | entropy | ahp:FILE");
  command->add_flag("--json", flags->json, "print JSON");
  return {command, [flags] { return RunTopsis(*flags); }};
}

}  // namespace sprung::cli
