#include "coordinator/analysis/doe_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "Eigen/Dense"
#include "absl/strings/str_cat.h"
#include "common/text/suggest.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "coordinator/analysis/distributions.h"

namespace sprung::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

absl::Status CheckData(const DoeData& data) {
  const std::size_t n = data.response.size();
  const std::size_t k = data.factor_names.size();
  if (k == 0) return absl::InvalidArgumentError("factors: none given");
  if (n == 0) return absl::InvalidArgumentError("response: no runs");
  if (data.factors.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("factors: ", data.factors.size(), " rows for ", n, " responses"));
  }
  if (!data.blocks.empty() && data.blocks.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("blocks: ", data.blocks.size(), " labels for ", n, " runs"));
  }
  std::set<std::string> names;
  for (const std::string& name : data.factor_names) {
    if (name.empty()) return absl::InvalidArgumentError("factors: a name is empty");
    if (!names.insert(name).second) {
      return absl::InvalidArgumentError(absl::StrCat("factors: ", name, " repeated"));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(data.response[i])) {
      return absl::InvalidArgumentError(
          absl::StrCat("response: run ", i + 1, " is not a finite number"));
    }
    if (data.factors[i].size() != k) {
      return absl::InvalidArgumentError(absl::StrCat(
          "factors: run ", i + 1, " has ", data.factors[i].size(), " values for ", k, " factors"));
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (!std::isfinite(data.factors[i][j])) {
        return absl::InvalidArgumentError(
            absl::StrCat("factor ", data.factor_names[j], ": run ", i + 1, " is not finite"));
      }
    }
  }
  return absl::OkStatus();
}

// The model's factor terms as sorted index lists, ordered by interaction order (stable).
absl::StatusOr<std::vector<std::vector<int>>> ResolveTerms(const DoeData& data,
                                                           const DoeAnalysisOptions& options) {
  const int k = static_cast<int>(data.factor_names.size());
  std::vector<std::vector<int>> terms;
  if (options.terms.empty()) {
    const int max_order = options.max_order == 0 ? k : std::min(options.max_order, k);
    // Order by order, then lexicographically by factor index: K, C, M, K*C, K*M, C*M, K*C*M.
    for (int order = 1; order <= max_order; ++order) {
      std::vector<int> pick(order);
      std::iota(pick.begin(), pick.end(), 0);
      while (true) {
        terms.push_back(pick);
        int i = order - 1;
        while (i >= 0 && pick[i] == k - order + i) --i;
        if (i < 0) break;
        ++pick[i];
        for (int j = i + 1; j < order; ++j) pick[j] = pick[j - 1] + 1;
      }
    }
    return terms;
  }
  std::map<std::string, int> index;
  for (int j = 0; j < k; ++j) index[data.factor_names[j]] = j;
  std::set<std::vector<int>> seen;
  for (std::size_t t = 0; t < options.terms.size(); ++t) {
    std::vector<int> term;
    for (const std::string& name : options.terms[t]) {
      auto it = index.find(name);
      if (it == index.end()) {
        return absl::InvalidArgumentError(absl::StrCat("terms[", t, "]: unknown factor '", name,
                                                       "' ",
                                                       text::KnownNamesHint(name, data.factor_names)));
      }
      term.push_back(it->second);
    }
    std::sort(term.begin(), term.end());
    if (std::adjacent_find(term.begin(), term.end()) != term.end()) {
      return absl::InvalidArgumentError(absl::StrCat("terms[", t, "]: a factor is repeated"));
    }
    if (!seen.insert(term).second) {
      return absl::InvalidArgumentError(absl::StrCat("terms[", t, "]: given twice"));
    }
    terms.push_back(term);
  }
  std::stable_sort(terms.begin(), terms.end(),
                   [](const auto& a, const auto& b) { return a.size() < b.size(); });
  return terms;
}

std::string TermName(const std::vector<int>& term, const std::vector<std::string>& names) {
  std::vector<std::string> parts;
  for (int f : term) parts.push_back(names[f]);
  return absl::StrJoin(parts, "*");
}

std::string GroupName(std::size_t order) {
  return order == 1 ? "Main Effects" : absl::StrCat(order, "-Way Interactions");
}

void FillTest(DoeEstimate& e, double variance, int df_error) {
  e.se = df_error > 0 ? std::sqrt(variance) : kNaN;
  e.t = e.coefficient / e.se;
  e.p = StudentTwoSidedP(e.t, df_error);
}

}  // namespace

absl::Status DoeAnalysisOptions::Validate() const {
  if (max_order < 0) return absl::InvalidArgumentError("max_order: must be >= 0 (0 = all)");
  if (!(alpha > 0 && alpha < 1)) return absl::InvalidArgumentError("alpha: must be in (0, 1)");
  for (std::size_t t = 0; t < terms.size(); ++t) {
    if (terms[t].empty()) return absl::InvalidArgumentError(absl::StrCat("terms[", t, "]: empty"));
  }
  return absl::OkStatus();
}

double DoeFit::Predict(const std::vector<double>& coded) const {
  SPRUNG_CHECK(coded.size() == coding.size());
  double y = constant.coefficient;
  for (const DoeEstimate& term : terms) {
    double x = 1.0;
    for (int f : term.factors) x *= coded[f];
    y += term.coefficient * x;
  }
  return y;
}

absl::StatusOr<DoeFit> AnalyzeDoe(const DoeData& data, const DoeAnalysisOptions& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  SPRUNG_RETURN_IF_ERROR(CheckData(data));
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::vector<int>> terms, ResolveTerms(data, options));
  const int n = static_cast<int>(data.response.size());
  const int k = static_cast<int>(data.factor_names.size());

  DoeFit fit;
  fit.runs = n;
  for (int j = 0; j < k; ++j) {
    FactorCoding coding{data.factor_names[j], INFINITY, -INFINITY};
    for (int i = 0; i < n; ++i) {
      coding.low = std::min(coding.low, data.factors[i][j]);
      coding.high = std::max(coding.high, data.factors[i][j]);
    }
    if (!(coding.low < coding.high)) {
      return absl::InvalidArgumentError(
          absl::StrCat("factor ", coding.name, ": needs at least two distinct values"));
    }
    fit.coding.push_back(coding);
  }

  std::vector<int> block_of(n, 0);
  if (!data.blocks.empty()) {
    std::map<std::string, int> number;
    for (int i = 0; i < n; ++i) {
      auto [it, added] = number.emplace(data.blocks[i], static_cast<int>(number.size()));
      if (added) fit.block_labels.push_back(data.blocks[i]);
      block_of[i] = it->second;
    }
  }
  const int block_columns = std::max(0, static_cast<int>(fit.block_labels.size()) - 1);

  // Columns: constant, block contrasts, then the factor terms. `source` groups them for the
  // ANOVA (0 constant, 1 blocks, 2 + t term t).
  const int p = 1 + block_columns + static_cast<int>(terms.size());
  if (n < p) {
    return absl::InvalidArgumentError(
        absl::StrCat("terms: the model has ", p, " columns but there are only ", n, " runs"));
  }
  Eigen::MatrixXd x(n, p);
  Eigen::VectorXd y(n);
  const int last_block = static_cast<int>(fit.block_labels.size()) - 1;
  for (int i = 0; i < n; ++i) {
    y(i) = data.response[i];
    x(i, 0) = 1.0;
    for (int b = 0; b < block_columns; ++b) {
      x(i, 1 + b) = block_of[i] == b ? 1.0 : block_of[i] == last_block ? -1.0 : 0.0;
    }
    for (std::size_t t = 0; t < terms.size(); ++t) {
      double v = 1.0;
      for (int f : terms[t]) v *= fit.coding[f].Code(data.factors[i][f]);
      x(i, 1 + block_columns + t) = v;
    }
  }
  auto column_name = [&](int c) -> std::string {
    if (c == 0) return "Constant";
    if (c <= block_columns) return "Blocks";
    return TermName(terms[c - 1 - block_columns], data.factor_names);
  };

  // Householder QR without pivoting keeps the column order, so (Q^T y)_c^2 is exactly the
  // sequential sum of squares of column c, and a vanishing R_cc says column c is a linear
  // combination of the columns before it.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(x);
  const Eigen::MatrixXd r = qr.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  for (int c = 0; c < p; ++c) {
    if (std::abs(r(c, c)) <= 1e-9 * x.col(c).norm()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "terms: ", column_name(c), " is aliased with earlier terms (not estimable)"));
    }
  }
  const Eigen::VectorXd qty = qr.householderQ().adjoint() * y;
  const Eigen::VectorXd beta = r.triangularView<Eigen::Upper>().solve(qty.head(p));
  const Eigen::MatrixXd r_inv =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd xtx_inv = r_inv * r_inv.transpose();
  const Eigen::MatrixXd q_thin = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);

  const Eigen::VectorXd fitted = x * beta;
  const Eigen::VectorXd residual = y - fitted;
  fit.df_error = n - p;
  fit.sse = residual.squaredNorm();
  fit.sst = (y.array() - y.mean()).square().sum();
  const double mse = fit.df_error > 0 ? fit.sse / fit.df_error : kNaN;
  fit.s = std::sqrt(mse);
  fit.r_squared = 1.0 - fit.sse / fit.sst;
  fit.adj_r_squared = 1.0 - mse / (fit.sst / (n - 1));
  fit.press = 0.0;
  for (int i = 0; i < n; ++i) {
    const double h = q_thin.row(i).squaredNorm();
    fit.fits.push_back(fitted(i));
    fit.residuals.push_back(residual(i));
    fit.leverages.push_back(h);
    // A run with leverage 1 is fitted exactly by any model containing it: no deleted
    // residual, so PRESS is undefined.
    fit.press = h < 1.0 - 1e-10 ? fit.press + std::pow(residual(i) / (1.0 - h), 2) : kNaN;
  }
  fit.pred_r_squared = 1.0 - fit.press / fit.sst;

  fit.constant.name = "Constant";
  fit.constant.coefficient = beta(0);
  fit.constant.effect = kNaN;
  FillTest(fit.constant, mse * xtx_inv(0, 0), fit.df_error);
  for (int b = 0; b < block_columns; ++b) {
    DoeEstimate e;
    e.name = block_columns == 1 ? "Block" : absl::StrCat("Block ", fit.block_labels[b]);
    e.coefficient = beta(1 + b);
    e.effect = kNaN;
    FillTest(e, mse * xtx_inv(1 + b, 1 + b), fit.df_error);
    fit.blocks.push_back(e);
  }
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const int c = 1 + block_columns + static_cast<int>(t);
    DoeEstimate e;
    e.name = column_name(c);
    e.factors = terms[t];
    e.coefficient = beta(c);
    e.effect = 2.0 * beta(c);
    FillTest(e, mse * xtx_inv(c, c), fit.df_error);
    fit.terms.push_back(e);
  }

  // Adjusted SS of a set of columns G: b_G' [(X'X)^-1]_GG^-1 b_G, the rise in SSE when G
  // leaves the full model (the extra-sum-of-squares principle), without refitting.
  auto adjusted_ss = [&](const std::vector<int>& columns) {
    const int g = static_cast<int>(columns.size());
    Eigen::MatrixXd v(g, g);
    Eigen::VectorXd b(g);
    for (int a = 0; a < g; ++a) {
      b(a) = beta(columns[a]);
      for (int c = 0; c < g; ++c) v(a, c) = xtx_inv(columns[a], columns[c]);
    }
    return b.dot(v.ldlt().solve(b));
  };
  auto make_row = [&](std::string source, bool group, const std::vector<int>& columns) {
    AnovaRow row;
    row.source = std::move(source);
    row.group = group;
    row.df = static_cast<int>(columns.size());
    for (int c : columns) row.seq_ss += qty(c) * qty(c);
    row.adj_ss = adjusted_ss(columns);
    row.adj_ms = row.adj_ss / row.df;
    row.f = row.adj_ms / mse;
    row.p = FisherUpperP(row.f, row.df, fit.df_error);
    return row;
  };
  if (block_columns > 0) {
    std::vector<int> columns(block_columns);
    std::iota(columns.begin(), columns.end(), 1);
    fit.anova.push_back(make_row("Blocks", false, columns));
  }
  for (std::size_t t = 0; t < terms.size();) {
    const std::size_t order = terms[t].size();
    std::size_t end = t;
    std::vector<int> columns;
    while (end < terms.size() && terms[end].size() == order) {
      columns.push_back(1 + block_columns + static_cast<int>(end));
      ++end;
    }
    fit.anova.push_back(make_row(GroupName(order), true, columns));
    for (int c : columns) fit.anova.push_back(make_row(column_name(c), false, {c}));
    t = end;
  }
  AnovaRow error;
  error.source = "Residual Error";
  error.df = fit.df_error;
  error.seq_ss = error.adj_ss = fit.sse;
  error.adj_ms = mse;
  error.f = error.p = kNaN;
  fit.anova.push_back(error);
  AnovaRow total;
  total.source = "Total";
  total.df = n - 1;
  total.seq_ss = fit.sst;
  total.adj_ss = total.adj_ms = total.f = total.p = kNaN;
  fit.anova.push_back(total);

  // Pareto of standardised effects (|t|); with no error estimate, of |effect| instead.
  fit.pareto.resize(fit.terms.size());
  std::iota(fit.pareto.begin(), fit.pareto.end(), 0);
  std::stable_sort(fit.pareto.begin(), fit.pareto.end(), [&](int a, int b) {
    if (fit.df_error > 0) return std::abs(fit.terms[a].t) > std::abs(fit.terms[b].t);
    return std::abs(fit.terms[a].effect) > std::abs(fit.terms[b].effect);
  });
  fit.pareto_critical_t = StudentQuantile(1.0 - options.alpha / 2.0, fit.df_error);
  return fit;
}

}  // namespace sprung::analysis
