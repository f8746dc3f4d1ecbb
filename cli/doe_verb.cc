// sprung doe design | analyze: designed experiments offline (coordinator/analysis/doe_*.h).
// `design` prints a full factorial or Latin hypercube run sheet; `analyze` fits measured runs
// from a CSV and prints Minitab-style coefficient and ANOVA tables.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "cli/verbs.h"
#include "coordinator/analysis/analysis_json.h"
#include "coordinator/analysis/csv_table.h"
#include "coordinator/analysis/doe_analysis.h"
#include "coordinator/analysis/doe_design.h"
#include "coordinator/analysis/response_optimizer.h"

namespace sprung::cli {
namespace {

constexpr const char* kDesignVerb = "doe design";
constexpr const char* kAnalyzeVerb = "doe analyze";

struct DesignFlags {
  std::vector<std::string> factors;  // "name:low:high[:levels]"
  int replicates = 1;
  int blocks = 1;
  uint64_t seed = 0;
  bool no_randomize = false;
  int lhs_points = 0;  // > 0: Latin hypercube instead of a factorial
  bool centered = false;
  bool csv = false;
  bool json = false;
};

struct AnalyzeFlags {
  std::string runs_path;
  std::string response;
  std::vector<std::string> factors;
  std::string block;
  int interactions = 0;
  std::vector<std::string> terms;  // "K", "K*M", ...
  double alpha = 0.05;
  std::string optimize;  // "", "min", "max", "target:T"
  bool json = false;
};

absl::StatusOr<analysis::DoeFactor> ParseFactor(const std::string& text) {
  const std::vector<std::string> parts = absl::StrSplit(text, ':');
  analysis::DoeFactor factor;
  const auto bad = [&] {
    return absl::InvalidArgumentError(
        absl::StrCat("--factor ", text, ": expected name:low:high[:levels] with numbers"));
  };
  if (parts.size() < 3 || parts.size() > 4 || parts[0].empty()) return bad();
  factor.name = parts[0];
  if (!absl::SimpleAtod(parts[1], &factor.low) || !absl::SimpleAtod(parts[2], &factor.high)) {
    return bad();
  }
  if (parts.size() == 4 && !absl::SimpleAtoi(parts[3], &factor.levels)) return bad();
  return factor;
}

void PrintDesign(const analysis::Design& design, bool csv) {
  const char* sep = csv ? "," : " ";
  std::cout << (csv ? "RunOrder,StdOrder,Replicate,Block"
                    : absl::StrFormat("%8s %8s %9s %5s", "RunOrder", "StdOrder", "Replicate",
                                      "Block"));
  for (const analysis::DoeFactor& f : design.factors) {
    std::cout << sep << (csv ? f.name : absl::StrFormat("%12s", f.name));
  }
  std::cout << "\n";
  for (const analysis::DesignRun& run : design.runs) {
    if (csv) {
      std::cout << run.run_order << "," << run.standard_order << "," << run.replicate << ","
                << run.block;
    } else {
      std::cout << absl::StrFormat("%8d %8d %9d %5d", run.run_order, run.standard_order,
                                   run.replicate, run.block);
    }
    for (double v : run.values) {
      std::cout << sep << (csv ? absl::StrFormat("%.10g", v) : absl::StrFormat("%12.6g", v));
    }
    std::cout << "\n";
  }
}

int RunDesign(const DesignFlags& flags) {
  std::vector<analysis::DoeFactor> factors;
  for (const std::string& text : flags.factors) {
    absl::StatusOr<analysis::DoeFactor> factor = ParseFactor(text);
    if (!factor.ok()) return Fail(kDesignVerb, factor.status(), kExitUsage);
    factors.push_back(*factor);
  }
  absl::StatusOr<analysis::Design> design;
  if (flags.lhs_points > 0) {
    analysis::LatinHypercubeOptions options;
    options.factors = factors;
    options.points = flags.lhs_points;
    options.centered = flags.centered;
    options.seed = flags.seed;
    design = analysis::LatinHypercube(options);
  } else {
    analysis::FullFactorialOptions options;
    options.factors = factors;
    options.replicates = flags.replicates;
    options.blocks = flags.blocks;
    options.randomize = !flags.no_randomize;
    options.seed = flags.seed;
    design = analysis::FullFactorial(options);
  }
  if (!design.ok()) return Fail(kDesignVerb, design.status(), kExitUsage);
  if (flags.json) {
    std::cout << analysis::DesignToJson(*design).dump(2) << "\n";
  } else {
    PrintDesign(*design, flags.csv);
  }
  return kExitOk;
}

// Columns that describe a run rather than set a factor; skipped when --factors is not given.
bool IsBookkeeping(const std::string& name) {
  // Compared in lower case (Minitab's worksheet writes RunOrder, StdOrder, PtType).
  static const std::set<std::string> kNames = {"run", "runorder", "stdorder", "std",
                                               "replicate", "pttype", "order"};
  return kNames.count(absl::AsciiStrToLower(name)) > 0;
}

std::string Cell(double x, const char* format) {
  return std::isfinite(x) ? absl::StrFormat(format, x) : std::string("*");
}

void PrintFit(const analysis::DoeFit& fit, const std::string& response) {
  std::cout << "Estimated Effects and Coefficients for " << response << " (coded units)\n\n";
  std::cout << absl::StrFormat("%-14s %10s %10s %10s %8s %7s\n", "Term", "Effect", "Coef",
                               "SE Coef", "T", "P");
  auto line = [](const analysis::DoeEstimate& e) {
    std::cout << absl::StrFormat("%-14s %10s %10s %10s %8s %7s\n", e.name,
                                 std::isnan(e.effect) ? "" : Cell(e.effect, "%.5f"),
                                 Cell(e.coefficient, "%.5f"), Cell(e.se, "%.5f"), Cell(e.t, "%.2f"),
                                 Cell(e.p, "%.3f"));
  };
  line(fit.constant);
  for (const auto& e : fit.blocks) line(e);
  for (const auto& e : fit.terms) line(e);
  std::cout << "\n"
            << absl::StrFormat("S = %s   PRESS = %s\n", Cell(fit.s, "%.6f"),
                               Cell(fit.press, "%.6f"))
            << absl::StrFormat("R-Sq = %s%%   R-Sq(pred) = %s%%   R-Sq(adj) = %s%%\n\n",
                               Cell(100 * fit.r_squared, "%.2f"),
                               Cell(100 * fit.pred_r_squared, "%.2f"),
                               Cell(100 * fit.adj_r_squared, "%.2f"));
  std::cout << "Analysis of Variance for " << response << " (coded units)\n\n";
  std::cout << absl::StrFormat("%-22s %4s %10s %10s %10s %8s %7s\n", "Source", "DF", "Seq SS",
                               "Adj SS", "Adj MS", "F", "P");
  for (const analysis::AnovaRow& row : fit.anova) {
    const std::string source = row.group || row.source == "Blocks" ||
                                       row.source == "Residual Error" || row.source == "Total"
                                   ? row.source
                                   : "  " + row.source;
    // Minitab leaves the cells that do not apply (F of the residual, MS of the total) blank.
    const auto cell = [](double x, const char* format) {
      return std::isnan(x) ? std::string() : Cell(x, format);
    };
    std::cout << absl::StrFormat("%-22s %4d %10s %10s %10s %8s %7s\n", source, row.df,
                                 cell(row.seq_ss, "%.5f"), cell(row.adj_ss, "%.5f"),
                                 cell(row.adj_ms, "%.5f"), cell(row.f, "%.2f"),
                                 cell(row.p, "%.3f"));
  }
  std::cout << "\nPareto of standardized effects (reference line t = "
            << Cell(fit.pareto_critical_t, "%.3f") << "):\n";
  for (int t : fit.pareto) {
    std::cout << absl::StrFormat("  %-14s |t| = %s\n", fit.terms[t].name,
                                 Cell(std::abs(fit.terms[t].t), "%.3f"));
  }
}

absl::StatusOr<analysis::ResponseGoal> ParseGoal(const std::string& text,
                                                 const analysis::DoeFit& fit,
                                                 const std::string& response) {
  analysis::ResponseGoal goal;
  goal.name = response;
  goal.fit = &fit;
  if (text == "min") {
    goal.goal = analysis::DesirabilityGoal::kMinimize;
  } else if (text == "max") {
    goal.goal = analysis::DesirabilityGoal::kMaximize;
  } else if (double target = 0;
             text.rfind("target:", 0) == 0 && absl::SimpleAtod(text.substr(7), &target)) {
    goal.goal = analysis::DesirabilityGoal::kTarget;
    goal.target = target;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("--optimize ", text, ": expected min, max or target:VALUE"));
  }
  return goal;
}

int RunAnalyze(const AnalyzeFlags& flags) {
  absl::StatusOr<std::string> text = ReadTextFile(flags.runs_path);
  if (!text.ok()) return Fail(kAnalyzeVerb, text.status(), kExitFailure);
  absl::StatusOr<analysis::CsvTable> table = analysis::ParseCsv(*text, flags.runs_path);
  if (!table.ok()) return Fail(kAnalyzeVerb, table.status(), kExitUsage);
  const auto usage = [&](const absl::Status& status) {
    return Fail(kAnalyzeVerb, status, kExitUsage);
  };

  absl::StatusOr<int> response = table->Column(flags.response);
  if (!response.ok()) {
    return usage(absl::InvalidArgumentError(
        absl::StrCat("--response ", std::string(response.status().message()))));
  }
  int block = -1;
  if (!flags.block.empty()) {
    absl::StatusOr<int> column = table->Column(flags.block);
    if (!column.ok()) {
      return usage(absl::InvalidArgumentError(
          absl::StrCat("--block ", std::string(column.status().message()))));
    }
    block = *column;
  }
  std::vector<int> factor_columns;
  analysis::DoeData data;
  if (!flags.factors.empty()) {
    for (const std::string& name : flags.factors) {
      absl::StatusOr<int> column = table->Column(name);
      if (!column.ok()) {
        return usage(absl::InvalidArgumentError(
            absl::StrCat("--factors ", std::string(column.status().message()))));
      }
      factor_columns.push_back(*column);
    }
  } else {
    for (int c = 0; c < static_cast<int>(table->header.size()); ++c) {
      if (c != *response && c != block && !IsBookkeeping(table->header[c])) {
        factor_columns.push_back(c);
      }
    }
  }
  for (int c : factor_columns) data.factor_names.push_back(table->header[c]);
  for (int r = 0; r < static_cast<int>(table->rows.size()); ++r) {
    std::vector<double> row;
    for (int c : factor_columns) {
      absl::StatusOr<double> value = table->Number(r, c);
      if (!value.ok()) return usage(value.status());
      row.push_back(*value);
    }
    data.factors.push_back(std::move(row));
    absl::StatusOr<double> y = table->Number(r, *response);
    if (!y.ok()) return usage(y.status());
    data.response.push_back(*y);
    if (block >= 0) data.blocks.push_back(table->rows[r][block]);
  }

  analysis::DoeAnalysisOptions options;
  options.max_order = flags.interactions;
  options.alpha = flags.alpha;
  for (const std::string& term : flags.terms) {
    std::vector<std::string> factors = absl::StrSplit(term, '*');
    options.terms.push_back(std::move(factors));
  }
  absl::StatusOr<analysis::DoeFit> fit = analysis::AnalyzeDoe(data, options);
  if (!fit.ok()) return usage(fit.status());

  std::optional<analysis::ResponseOptimum> optimum;
  if (!flags.optimize.empty()) {
    absl::StatusOr<analysis::ResponseGoal> goal = ParseGoal(flags.optimize, *fit, flags.response);
    if (!goal.ok()) return usage(goal.status());
    absl::StatusOr<analysis::ResponseOptimum> found = analysis::OptimizeResponses({*goal});
    if (!found.ok()) return usage(found.status());
    optimum = *found;
  }

  if (flags.json) {
    nlohmann::json out = analysis::DoeFitToJson(*fit, flags.response);
    out["optimum"] = optimum ? analysis::OptimumToJson(*optimum, *fit) : nullptr;
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  PrintFit(*fit, flags.response);
  if (optimum) {
    std::cout << "\nResponse optimiser (" << flags.optimize << "), blocks averaged:\n";
    for (std::size_t f = 0; f < fit->coding.size(); ++f) {
      std::cout << absl::StrFormat("  %-12s = %-12.6g (coded %+.4f)\n", fit->coding[f].name,
                                   optimum->natural[f], optimum->coded[f]);
    }
    std::cout << absl::StrFormat("  predicted %s = %.6g, desirability %.4f\n", flags.response,
                                 optimum->predicted[0], optimum->composite);
  }
  return kExitOk;
}

}  // namespace

Verb AddDoeVerb(CLI::App& app) {
  auto design = std::make_shared<DesignFlags>();
  auto analyze = std::make_shared<AnalyzeFlags>();
  CLI::App* command = app.add_subcommand("doe", "designed experiments, offline");
  command->require_subcommand(1);

  CLI::App* design_cmd = command->add_subcommand(
      "design", "print a full factorial (or --lhs Latin hypercube) run sheet");
  design_cmd->add_option("--factor", design->factors, "name:low:high[:levels], repeatable")
      ->required();
  design_cmd->add_option("--replicates", design->replicates, "copies of the factorial");
  design_cmd->add_option("--blocks", design->blocks, "blocks of whole replicates");
  design_cmd->add_option("--seed", design->seed, "seed of the run-order shuffle");
  design_cmd->add_flag("--no-randomize", design->no_randomize, "keep standard order");
  design_cmd->add_option("--lhs", design->lhs_points, "Latin hypercube with this many points");
  design_cmd->add_flag("--centered", design->centered, "LHS points at bin centres");
  design_cmd->add_flag("--csv", design->csv, "print CSV");
  design_cmd->add_flag("--json", design->json, "print JSON");

  CLI::App* analyze_cmd =
      command->add_subcommand("analyze", "fit measured runs: effects, ANOVA, R^2");
  analyze_cmd->add_option("runs", analyze->runs_path, "CSV of runs with a header row")->required();
  analyze_cmd->add_option("--response", analyze->response, "the response column")->required();
  analyze_cmd
      ->add_option("--factors", analyze->factors,
                   "factor columns (default: every column but the response, the block and "
                   "Run, RunOrder, StdOrder, Std, Order, Replicate, PtType in any case)")
      ->delimiter(',');
  analyze_cmd->add_option("--block", analyze->block, "the block column");
  analyze_cmd->add_option("--interactions", analyze->interactions,
                          "highest interaction order (default: all)");
  analyze_cmd
      ->add_option("--terms", analyze->terms, "explicit model terms, e.g. K,C,M,K*M,C*M,K*C*M")
      ->delimiter(',');
  analyze_cmd->add_option("--alpha", analyze->alpha, "significance of the Pareto line");
  analyze_cmd->add_option("--optimize", analyze->optimize,
                          "response optimiser: min | max | target:VALUE");
  analyze_cmd->add_flag("--json", analyze->json, "print JSON");

  return {command,
          [=] { return design_cmd->parsed() ? RunDesign(*design) : RunAnalyze(*analyze); }};
}

}  // namespace sprung::cli
