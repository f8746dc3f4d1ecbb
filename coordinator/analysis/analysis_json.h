// The analyses' results as JSON with stable keys, for `sprung ... --json` and for storing a
// study's decision. Numbers are JSON numbers; NaN and infinities (an undefined p value, a
// PRESS with a leverage of 1) print as null. Pure functions; thread-safe.
//
//   TopsisToJson: {"weighting": "entropy", "criteria": [{"name", "sense", "weight"}],
//     "ideal": [...], "anti_ideal": [...], "ahp": null | {"weights", "lambda_max",
//     "consistency_index", "random_index", "consistency_ratio"}, "warnings": [...],
//     "alternatives": [{"name", "rank", "closeness", "distance_to_ideal",
//     "distance_to_anti_ideal"}] (input order), "order": [names, best first]}
//   DoeFitToJson: {"response", "factors": [{"name", "low", "high"}], "blocks": [labels],
//     "coefficients": [{"term", "effect", "coef", "se", "t", "p"}] (constant, blocks, terms),
//     "anova": [{"source", "group", "df", "seq_ss", "adj_ss", "adj_ms", "f", "p"}],
//     "summary": {"runs", "df_error", "s", "r_squared", "adj_r_squared", "pred_r_squared",
//     "press", "sse", "sst"}, "pareto": {"critical_t", "terms": [names, largest |t| first]},
//     "runs": [{"fit", "residual", "leverage"}]}
//   DesignToJson: {"factors": [{"name", "low", "high", "levels"}], "runs": [{"run_order",
//     "standard_order", "replicate", "block", "values": {name: value}}]}
#ifndef SPRUNG_COORDINATOR_ANALYSIS_ANALYSIS_JSON_H_
#define SPRUNG_COORDINATOR_ANALYSIS_ANALYSIS_JSON_H_

#include <string>
#include <vector>

#include "coordinator/analysis/doe_analysis.h"
#include "coordinator/analysis/doe_design.h"
#include "coordinator/analysis/response_optimizer.h"
#include "coordinator/analysis/topsis.h"
#include "nlohmann/json.hpp"

namespace sprung::analysis {

std::string WeightingName(TopsisWeighting weighting);  // "equal", "given", "entropy", "ahp"

// REQUIRES: alternatives.size() == result.closeness.size(), criteria as passed to Topsis.
nlohmann::json TopsisToJson(const TopsisResult& result,
                            const std::vector<TopsisCriterion>& criteria,
                            const std::vector<std::string>& alternatives,
                            TopsisWeighting weighting);

nlohmann::json DoeFitToJson(const DoeFit& fit, const std::string& response);

nlohmann::json DesignToJson(const Design& design);

// {"coded": {name: x}, "natural": {name: x}, "predicted": [...], "desirability": [...],
//  "composite": D}, factor names from `fit`.
nlohmann::json OptimumToJson(const ResponseOptimum& optimum, const DoeFit& fit);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_ANALYSIS_JSON_H_
