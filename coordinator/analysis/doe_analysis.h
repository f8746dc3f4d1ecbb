// Analysis of a designed experiment the way Minitab's "Analyze Factorial Design" reports it (Tables
// 4 to 6 of the quarter-car rig DOE paper, docs/references.md, 003): least squares in coded units
// with block and interaction terms; effects, coefficients, standard errors, t and p; an ANOVA table
// with sequential and adjusted sums of squares; S, R^2, adjusted R^2, PRESS and predicted R^2;
// residuals, fits and leverages; a Pareto ranking of the standardised effects.
//
// Coding: each factor maps its smallest observed value to -1 and its largest to +1
// (coded = (x - centre) / half-range), so two-level factors are exactly -1/+1 and a term is a
// product of coded factors. Blocks use Minitab's effect coding: with b blocks, b - 1 columns,
// column k is +1 in block k, -1 in the last block, 0 elsewhere, so the constant is the mean
// over blocks and the coefficients sum to zero across blocks. Block labels are numbered in
// order of first appearance.
//
// Pure function; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_DOE_ANALYSIS_H_
#define SPRUNG_COORDINATOR_ANALYSIS_DOE_ANALYSIS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/analysis/criteria_weights.h"

namespace sprung::analysis {

struct DoeData {
  std::vector<std::string> factor_names;
  Matrix factors;                   // runs x factors, natural units
  std::vector<double> response;     // one per run
  std::vector<std::string> blocks;  // one label per run, or empty for no blocks
};

struct DoeAnalysisOptions {
  // The model's terms as lists of factor names ({"K"}, {"K", "M"}, ...). Empty: every
  // product of distinct factors up to max_order. Terms are reported in order of their
  // order (main effects, then 2-way, ...), otherwise as given.
  std::vector<std::vector<std::string>> terms;
  // Highest interaction order of the default terms; 0 means all (the full factorial model).
  int max_order = 0;
  // Significance level of the Pareto reference line t(1 - alpha / 2, df_error). In (0, 1).
  double alpha = 0.05;

  // OK, or INVALID_ARGUMENT naming the field (max_order, alpha, terms[i]).
  absl::Status Validate() const;
};

struct FactorCoding {
  std::string name;
  double low = 0;   // natural value coded -1
  double high = 0;  // natural value coded +1
  double Code(double natural) const { return (2 * natural - (high + low)) / (high - low); }
  double Decode(double coded) const { return (high + low) / 2 + coded * (high - low) / 2; }
};

struct DoeEstimate {
  std::string name;          // "Constant", "Block", "Block 2", "K", "K*M", ...
  std::vector<int> factors;  // indices into DoeFit::coding; empty for constant and blocks
  double effect = 0;         // 2 x coefficient for factor terms (the low-to-high change); NaN
                             // for the constant and blocks, which have no effect
  double coefficient = 0;
  double se = 0;  // NaN when there are no residual degrees of freedom
  double t = 0;
  double p = 0;  // two-sided
};

struct AnovaRow {
  std::string source;  // "Blocks", "Main Effects", "K", "2-Way Interactions", ...,
                       // "Residual Error", "Total"
  bool group = false;  // a summary row over the single terms that follow it
  int df = 0;
  double seq_ss = 0;  // sum of squares added when the row's columns enter in table order
  double adj_ss = 0;  // sum of squares lost when they leave the full model
  double adj_ms = 0;  // adj_ss / df; NaN for Total
  double f = 0;       // adj_ms / MS_error; NaN for residual and total rows
  double p = 0;       // upper tail of F(df, df_error); NaN where f is
};

struct DoeFit {
  std::vector<FactorCoding> coding;
  std::vector<std::string> block_labels;  // in block-number order
  DoeEstimate constant;
  std::vector<DoeEstimate> blocks;  // b - 1 of them
  std::vector<DoeEstimate> terms;   // factor terms, in model order
  std::vector<AnovaRow> anova;

  int runs = 0;
  int df_error = 0;
  double sse = 0;             // residual sum of squares
  double sst = 0;             // total sum of squares about the mean
  double s = 0;               // sqrt(sse / df_error)
  double r_squared = 0;       // 1 - sse / sst
  double adj_r_squared = 0;   // 1 - (sse / df_error) / (sst / (n - 1))
  double press = 0;           // sum (e_i / (1 - h_ii))^2; NaN when some h_ii is 1
  double pred_r_squared = 0;  // 1 - press / sst
  std::vector<double> fits, residuals, leverages;  // per run, in input order

  // Pareto chart: indices into `terms`, largest |t| first, and the reference line.
  std::vector<int> pareto;
  double pareto_critical_t = 0;  // NaN without residual degrees of freedom

  // The fitted response at coded factor values (one per coding entry), averaged over
  // blocks. REQUIRES: coded.size() == coding.size().
  double Predict(const std::vector<double>& coded) const;
};

// INVALID_ARGUMENT when the data are ragged, empty or not finite, a factor has fewer than two
// distinct values, a term names an unknown factor or repeats one or a term, the block list
// has the wrong length, there are fewer runs than model columns, or a column is aliased
// with earlier ones (the message names the term).
absl::StatusOr<DoeFit> AnalyzeDoe(const DoeData& data, const DoeAnalysisOptions& options);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_DOE_ANALYSIS_H_
