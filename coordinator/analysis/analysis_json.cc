#include "coordinator/analysis/analysis_json.h"

#include <cmath>

namespace sprung::analysis {
namespace {

// nlohmann would print NaN as null too, but only when dumping; being explicit keeps the
// json value itself comparable in tests.
nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

nlohmann::json Numbers(const std::vector<double>& xs) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : xs) out.push_back(Number(x));
  return out;
}

nlohmann::json EstimateToJson(const DoeEstimate& e) {
  return {{"term", e.name},     {"effect", Number(e.effect)}, {"coef", Number(e.coefficient)},
          {"se", Number(e.se)}, {"t", Number(e.t)},           {"p", Number(e.p)}};
}

}  // namespace

std::string WeightingName(TopsisWeighting weighting) {
  switch (weighting) {
    case TopsisWeighting::kEqual:
      return "equal";
    case TopsisWeighting::kGiven:
      return "given";
    case TopsisWeighting::kEntropy:
      return "entropy";
    case TopsisWeighting::kAhp:
      return "ahp";
  }
  return "unknown";
}

nlohmann::json TopsisToJson(const TopsisResult& result,
                            const std::vector<TopsisCriterion>& criteria,
                            const std::vector<std::string>& alternatives,
                            TopsisWeighting weighting) {
  nlohmann::json out;
  out["weighting"] = WeightingName(weighting);
  out["criteria"] = nlohmann::json::array();
  for (std::size_t j = 0; j < criteria.size(); ++j) {
    out["criteria"].push_back(
        {{"name", criteria[j].name},
         {"sense", criteria[j].sense == CriterionSense::kBenefit ? "benefit" : "cost"},
         {"weight", Number(result.weights[j])}});
  }
  out["ideal"] = Numbers(result.ideal);
  out["anti_ideal"] = Numbers(result.anti_ideal);
  out["ahp"] = nullptr;
  if (result.ahp) {
    out["ahp"] = {{"weights", Numbers(result.ahp->weights)},
                  {"lambda_max", Number(result.ahp->lambda_max)},
                  {"consistency_index", Number(result.ahp->consistency_index)},
                  {"random_index", Number(result.ahp->random_index)},
                  {"consistency_ratio", Number(result.ahp->consistency_ratio)}};
  }
  out["warnings"] = result.warnings;
  out["alternatives"] = nlohmann::json::array();
  for (std::size_t i = 0; i < alternatives.size(); ++i) {
    out["alternatives"].push_back(
        {{"name", alternatives[i]},
         {"rank", result.rank[i]},
         {"closeness", Number(result.closeness[i])},
         {"distance_to_ideal", Number(result.distance_to_ideal[i])},
         {"distance_to_anti_ideal", Number(result.distance_to_anti_ideal[i])}});
  }
  out["order"] = nlohmann::json::array();
  for (int i : result.order) out["order"].push_back(alternatives[i]);
  return out;
}

nlohmann::json DoeFitToJson(const DoeFit& fit, const std::string& response) {
  nlohmann::json out;
  out["response"] = response;
  out["factors"] = nlohmann::json::array();
  for (const FactorCoding& c : fit.coding) {
    out["factors"].push_back({{"name", c.name}, {"low", c.low}, {"high", c.high}});
  }
  out["blocks"] = fit.block_labels;
  out["coefficients"] = nlohmann::json::array({EstimateToJson(fit.constant)});
  for (const DoeEstimate& e : fit.blocks) out["coefficients"].push_back(EstimateToJson(e));
  for (const DoeEstimate& e : fit.terms) out["coefficients"].push_back(EstimateToJson(e));
  out["anova"] = nlohmann::json::array();
  for (const AnovaRow& row : fit.anova) {
    out["anova"].push_back({{"source", row.source},
                            {"group", row.group},
                            {"df", row.df},
                            {"seq_ss", Number(row.seq_ss)},
                            {"adj_ss", Number(row.adj_ss)},
                            {"adj_ms", Number(row.adj_ms)},
                            {"f", Number(row.f)},
                            {"p", Number(row.p)}});
  }
  out["summary"] = {{"runs", fit.runs},
                    {"df_error", fit.df_error},
                    {"s", Number(fit.s)},
                    {"r_squared", Number(fit.r_squared)},
                    {"adj_r_squared", Number(fit.adj_r_squared)},
                    {"pred_r_squared", Number(fit.pred_r_squared)},
                    {"press", Number(fit.press)},
                    {"sse", Number(fit.sse)},
                    {"sst", Number(fit.sst)}};
  nlohmann::json pareto = nlohmann::json::array();
  for (int t : fit.pareto) pareto.push_back(fit.terms[t].name);
  out["pareto"] = {{"critical_t", Number(fit.pareto_critical_t)}, {"terms", pareto}};
  out["runs"] = nlohmann::json::array();
  for (std::size_t i = 0; i < fit.fits.size(); ++i) {
    out["runs"].push_back({{"fit", Number(fit.fits[i])},
                           {"residual", Number(fit.residuals[i])},
                           {"leverage", Number(fit.leverages[i])}});
  }
  return out;
}

nlohmann::json DesignToJson(const Design& design) {
  nlohmann::json out;
  out["factors"] = nlohmann::json::array();
  for (const DoeFactor& f : design.factors) {
    out["factors"].push_back(
        {{"name", f.name}, {"low", f.low}, {"high", f.high}, {"levels", f.levels}});
  }
  out["runs"] = nlohmann::json::array();
  for (const DesignRun& run : design.runs) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t f = 0; f < design.factors.size(); ++f) {
      values[design.factors[f].name] = run.values[f];
    }
    out["runs"].push_back({{"run_order", run.run_order},
                           {"standard_order", run.standard_order},
                           {"replicate", run.replicate},
                           {"block", run.block},
                           {"values", values}});
  }
  return out;
}

nlohmann::json OptimumToJson(const ResponseOptimum& optimum, const DoeFit& fit) {
  nlohmann::json coded = nlohmann::json::object(), natural = nlohmann::json::object();
  for (std::size_t f = 0; f < fit.coding.size(); ++f) {
    coded[fit.coding[f].name] = optimum.coded[f];
    natural[fit.coding[f].name] = optimum.natural[f];
  }
  return {{"coded", coded},
          {"natural", natural},
          {"predicted", Numbers(optimum.predicted)},
          {"desirability", Numbers(optimum.desirability)},
          {"composite", Number(optimum.composite)}};
}

}  // namespace sprung::analysis
