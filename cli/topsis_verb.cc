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
#include "cli/topsis_flags.h"
#include "cli/verbs.h"
#include "common/text/suggest.h"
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
  absl::StatusOr<TopsisWeights> weights = ParseWeightsFlag(flags.weights, weighted);
  if (!weights.ok()) return Fail(kVerb, weights.status(), kExitUsage);
  analysis::TopsisOptions options;
  options.weighting = weights->weighting;
  absl::StatusOr<std::string> text = ReadTextFile(flags.matrix_path);
  if (!text.ok()) return Fail(kVerb, text.status(), kExitFailure);
  absl::StatusOr<CsvTable> table = analysis::ParseCsv(*text, flags.matrix_path);
  if (!table.ok()) return Fail(kVerb, table.status(), kExitUsage);
  std::vector<int> columns;
  for (const TopsisCriterion& criterion : criteria) {
    absl::StatusOr<int> column = table->Column(criterion.name);
    if (!column.ok() || *column == 0) {
      const std::vector<std::string> criteria_columns(table->header.begin() + 1,
                                                      table->header.end());
      return Fail(kVerb,
                  absl::InvalidArgumentError(absl::StrCat(
                      "--criteria ", criterion.name, ": ", flags.matrix_path,
                      " has no such criterion column ",
                      text::KnownNamesHint(criterion.name, criteria_columns))),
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
  if (!weights->ahp_path.empty()) {
    absl::StatusOr<analysis::Matrix> pairwise = LoadPairwise(weights->ahp_path, criteria);
    if (!pairwise.ok()) {
      return Fail(kVerb, pairwise.status(),
                  absl::IsInvalidArgument(pairwise.status()) ? kExitUsage : kExitFailure);
    }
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
