// Ref. 003's 2^3 factorial (K, C, M; cam speed as the block; 2 replicates) analysed from its
// Table 3, against (a) an independent difference-of-means computation, exactly, and (b) the
// paper's Minitab output (Tables 4 to 6).
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "coordinator/analysis/csv_table.h"
#include "coordinator/analysis/doe_analysis.h"
#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

const std::vector<std::vector<std::string>> kPaperTerms = {{"K"},      {"C"},      {"M"},
                                                           {"K", "M"}, {"C", "M"}, {"K", "C", "M"}};

DoeData ReadSeed003() {
  std::ifstream in(std::string(SPRUNG_ANALYSIS_TESTDATA) + "/seed003_table3.csv");
  std::stringstream text;
  text << in.rdbuf();
  const CsvTable table = ParseCsv(text.str(), "seed003_table3.csv").value();
  DoeData data;
  data.factor_names = {"K", "C", "M"};
  const int block = table.Column("Block").value();
  const int response = table.Column("RC").value();
  for (int r = 0; r < static_cast<int>(table.rows.size()); ++r) {
    std::vector<double> row;
    for (const std::string& name : data.factor_names) {
      row.push_back(table.Number(r, table.Column(name).value()).value());
    }
    data.factors.push_back(row);
    data.response.push_back(table.Number(r, response).value());
    data.blocks.push_back(table.rows[r][block]);
  }
  return data;
}

// The reading under which every printed Minitab figure is reproduced: runs 2, 5, 9 and 14
// (1-based, paper run order) lost a trailing 5 in the printed table.
DoeData ReadSeed003AsMinitabSawIt() {
  DoeData data = ReadSeed003();
  for (int run : {2, 5, 9, 14}) data.response[run - 1] += 0.005;
  return data;
}

DoeFit FitPaperModel(const DoeData& data) {
  DoeAnalysisOptions options;
  options.terms = kPaperTerms;
  return AnalyzeDoe(data, options).value();
}

const DoeEstimate& Term(const DoeFit& fit, const std::string& name) {
  for (const DoeEstimate& e : fit.terms) {
    if (e.name == name) return e;
  }
  ADD_FAILURE() << "no term " << name;
  return fit.constant;
}

const AnovaRow& Row(const DoeFit& fit, const std::string& source) {
  for (const AnovaRow& row : fit.anova) {
    if (row.source == source) return row;
  }
  ADD_FAILURE() << "no ANOVA row " << source;
  return fit.anova.front();
}

// The reference: in an orthogonal two-level design the effect of a term is the mean response
// where its sign product is +1 minus the mean where it is -1, its sum of squares is
// n effect^2 / 4, and every leverage is p / n. No least squares involved.
struct Reference {
  double mean = 0, block_coefficient = 0, sst = 0, sse = 0, press = 0, s = 0;
  std::map<std::string, double> effect, ss;
};

Reference ComputeReference(const DoeData& data) {
  const int n = static_cast<int>(data.response.size());
  const std::map<std::string, std::vector<int>> terms = {
      {"K", {0}}, {"C", {1}}, {"M", {2}}, {"K*M", {0, 2}}, {"C*M", {1, 2}}, {"K*C*M", {0, 1, 2}}};
  const double high[] = {26000, 673, 81};
  Reference ref;
  for (double y : data.response) ref.mean += y / n;
  for (double y : data.response) ref.sst += (y - ref.mean) * (y - ref.mean);
  auto contrast = [&](auto sign_of) {
    double plus = 0, minus = 0;
    int n_plus = 0;
    for (int i = 0; i < n; ++i) {
      if (sign_of(i) > 0) {
        plus += data.response[i];
        ++n_plus;
      } else {
        minus += data.response[i];
      }
    }
    return plus / n_plus - minus / (n - n_plus);
  };
  ref.block_coefficient = contrast([&](int i) { return data.blocks[i] == "1" ? 1 : -1; }) / 2;
  double ss_model = n * ref.block_coefficient * ref.block_coefficient;
  std::vector<double> fits(n, ref.mean);
  for (int i = 0; i < n; ++i) fits[i] += ref.block_coefficient * (data.blocks[i] == "1" ? 1 : -1);
  for (const auto& [name, factors] : terms) {
    auto sign = [&](int i) {
      int s = 1;
      for (int f : factors) s *= data.factors[i][f] == high[f] ? 1 : -1;
      return s;
    };
    ref.effect[name] = contrast(sign);
    ref.ss[name] = n * ref.effect[name] * ref.effect[name] / 4;
    ss_model += ref.ss[name];
    for (int i = 0; i < n; ++i) fits[i] += ref.effect[name] / 2 * sign(i);
  }
  ref.sse = ref.sst - ss_model;
  const int p = 8;
  ref.s = std::sqrt(ref.sse / (n - p));
  for (int i = 0; i < n; ++i) {
    ref.press += std::pow((data.response[i] - fits[i]) / (1.0 - double(p) / n), 2);
  }
  return ref;
}

TEST(Seed003, EffectsSumsOfSquaresAndRSquaredEqualTheDirectComputation) {
  const DoeData data = ReadSeed003();
  ASSERT_EQ(data.response.size(), 16u);
  const DoeFit fit = FitPaperModel(data);
  const Reference ref = ComputeReference(data);
  EXPECT_NEAR(fit.constant.coefficient, ref.mean, 1e-12);
  ASSERT_EQ(fit.blocks.size(), 1u);
  EXPECT_EQ(fit.blocks[0].name, "Block");
  EXPECT_NEAR(fit.blocks[0].coefficient, ref.block_coefficient, 1e-12);
  for (const auto& [name, effect] : ref.effect) {
    EXPECT_NEAR(Term(fit, name).effect, effect, 1e-12) << name;
    EXPECT_NEAR(Term(fit, name).coefficient, effect / 2, 1e-12) << name;
    EXPECT_NEAR(Row(fit, name).seq_ss, ref.ss.at(name), 1e-12) << name;
    EXPECT_NEAR(Row(fit, name).adj_ss, ref.ss.at(name), 1e-12) << name;
  }
  EXPECT_NEAR(fit.sst, ref.sst, 1e-12);
  EXPECT_NEAR(fit.sse, ref.sse, 1e-12);
  EXPECT_NEAR(fit.r_squared, 1 - ref.sse / ref.sst, 1e-12);
  EXPECT_NEAR(fit.s, ref.s, 1e-12);
  EXPECT_NEAR(fit.press, ref.press, 1e-12);
  for (double h : fit.leverages) EXPECT_NEAR(h, 0.5, 1e-12);
  EXPECT_EQ(fit.df_error, 8);
  // The ANOVA adds up: blocks + groups + residual = total.
  double seq = 0;
  for (const AnovaRow& row : fit.anova) {
    if (!row.group && row.source != "Total") seq += row.seq_ss;
  }
  EXPECT_NEAR(seq, fit.sst, 1e-12);
}

// Minitab's figures (the paper's Tables 4 to 6) from the printed runs: within a few
// thousandths, the printed table having lost digits.
TEST(Seed003, PrintedRunsGiveThePapersFiguresWithinAFewThousandths) {
  const DoeFit fit = FitPaperModel(ReadSeed003());
  const double kFew = 0.005;
  EXPECT_NEAR(Term(fit, "K").effect, -0.10375, kFew);
  EXPECT_NEAR(Term(fit, "C").effect, 0.41250, kFew);
  EXPECT_NEAR(Term(fit, "M").effect, 0.13750, kFew);
  EXPECT_NEAR(Term(fit, "K*M").effect, -0.15250, kFew);
  EXPECT_NEAR(Term(fit, "C*M").effect, 0.14625, kFew);
  EXPECT_NEAR(Term(fit, "K*C*M").effect, -0.17625, kFew);
  EXPECT_NEAR(fit.constant.coefficient, 0.67438, kFew);
  EXPECT_NEAR(fit.blocks[0].coefficient, -0.06437, kFew);
  EXPECT_NEAR(fit.s, 0.144976, kFew);
  EXPECT_NEAR(fit.r_squared, 0.8742, kFew);
  EXPECT_NEAR(fit.adj_r_squared, 0.7641, kFew);
  EXPECT_NEAR(fit.pred_r_squared, 0.4968, kFew);
  EXPECT_NEAR(fit.press, 0.672575, kFew);
}

// With the four lost digits restored, every printed figure is reproduced to its last digit.
TEST(Seed003, RestoredRunsReproduceEveryPrintedMinitabDigit) {
  const DoeFit fit = FitPaperModel(ReadSeed003AsMinitabSawIt());
  // One unit of the fifth decimal: exact halves (0.051875, 0.680625) print either way.
  const double kLastDigit = 1e-5;
  // Table 4: effect, coefficient, SE, T, P.
  struct Line {
    std::string term;
    double effect, coef, t, p;
  };
  for (const Line& line : std::vector<Line>{{"K", -0.10375, -0.05188, -1.43, 0.190},
                                            {"C", 0.41250, 0.20625, 5.69, 0.000},
                                            {"M", 0.13750, 0.06875, 1.90, 0.094},
                                            {"K*M", -0.15250, -0.07625, -2.10, 0.069},
                                            {"C*M", 0.14625, 0.07313, 2.02, 0.078},
                                            {"K*C*M", -0.17625, -0.08813, -2.43, 0.041}}) {
    const DoeEstimate& e = Term(fit, line.term);
    EXPECT_NEAR(e.effect, line.effect, 5e-6) << line.term;
    EXPECT_NEAR(e.coefficient, line.coef, kLastDigit) << line.term;
    EXPECT_NEAR(e.se, 0.03624, 5e-6) << line.term;
    EXPECT_NEAR(e.t, line.t, 5e-3) << line.term;
    EXPECT_NEAR(e.p, line.p, 5e-4) << line.term;
  }
  EXPECT_NEAR(fit.constant.coefficient, 0.67438, 5e-6);
  EXPECT_NEAR(fit.constant.t, 18.61, 5e-3);
  EXPECT_NEAR(fit.blocks[0].coefficient, -0.06437, kLastDigit);  // -0.064375
  EXPECT_NEAR(fit.blocks[0].p, 0.114, 5e-4);
  // Table 5.
  EXPECT_NEAR(fit.s, 0.144976, 5e-7);
  EXPECT_NEAR(fit.press, 0.672575, 5e-7);
  EXPECT_NEAR(fit.r_squared, 0.8742, 5e-5);
  EXPECT_NEAR(fit.pred_r_squared, 0.4968, 5e-5);
  EXPECT_NEAR(fit.adj_r_squared, 0.7641, 5e-5);
  // Table 6: DF, Seq SS = Adj SS (orthogonal design), Adj MS, F, P.
  struct AnovaLine {
    std::string source;
    int df;
    double ss, ms, f, p;
  };
  for (const AnovaLine& line :
       std::vector<AnovaLine>{{"Blocks", 1, 0.06631, 0.06631, 3.15, 0.114},
                              {"Main Effects", 3, 0.79931, 0.26644, 12.68, 0.002},
                              {"K", 1, 0.04306, 0.04306, 2.05, 0.190},
                              {"C", 1, 0.68063, 0.68063, 32.38, 0.000},
                              {"M", 1, 0.07562, 0.07562, 3.60, 0.094},
                              {"2-Way Interactions", 2, 0.17858, 0.08929, 4.25, 0.055},
                              {"K*M", 1, 0.09302, 0.09302, 4.43, 0.069},
                              {"C*M", 1, 0.08556, 0.08556, 4.07, 0.078},
                              {"3-Way Interactions", 1, 0.12426, 0.12426, 5.91, 0.041},
                              {"Residual Error", 8, 0.16814, 0.02102, NAN, NAN}}) {
    const AnovaRow& row = Row(fit, line.source);
    EXPECT_EQ(row.df, line.df) << line.source;
    EXPECT_NEAR(row.seq_ss, line.ss, kLastDigit) << line.source;
    EXPECT_NEAR(row.adj_ss, line.ss, kLastDigit) << line.source;
    EXPECT_NEAR(row.adj_ms, line.ms, kLastDigit) << line.source;
    if (!std::isnan(line.f)) {
      EXPECT_NEAR(row.f, line.f, 5e-3) << line.source;
      EXPECT_NEAR(row.p, line.p, 5e-4) << line.source;
    }
  }
  EXPECT_NEAR(Row(fit, "Total").seq_ss, 1.33659, 5e-6);
  EXPECT_EQ(Row(fit, "Total").df, 15);
  // The Pareto chart's reference line, t(0.975, 8) = 2.306 in the paper; C tallest, then
  // K*C*M.
  EXPECT_NEAR(fit.pareto_critical_t, 2.306, 5e-4);
  EXPECT_EQ(fit.terms[fit.pareto[0]].name, "C");
  EXPECT_EQ(fit.terms[fit.pareto[1]].name, "K*C*M");
}

}  // namespace
}  // namespace sprung::analysis
