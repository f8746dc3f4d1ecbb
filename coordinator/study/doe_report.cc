// The "doe" analysis: the quarter-car rig's regression (docs/references.md, 003) and ANOVA of every
// response over the stored runs.
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/analysis/analysis_json.h"
#include "coordinator/study/study_reports.h"

namespace sprung::coordinator {

absl::StatusOr<nlohmann::json> DoeReport(const FinishContext& context,
                                         const StoredResults& results) {
  const StudyPlan& plan = *context.plan;
  const DoeDef& doe = *plan.doe();
  bool blocked = false;
  for (const auto& run : doe.design.runs) blocked = blocked || run.block != 1;

  analysis::DoeData data;
  for (const auto& f : doe.design.factors) data.factor_names.push_back(f.name);
  std::vector<const storage::EvaluationRecord*> used;
  nlohmann::json runs = nlohmann::json::array(), excluded = nlohmann::json::array();
  for (size_t i = 0; i < doe.design.runs.size(); ++i) {
    const analysis::DesignRun& run = doe.design.runs[i];
    auto it = results.by_id.find(static_cast<int64_t>(i));
    nlohmann::json values = nlohmann::json::object();
    for (size_t f = 0; f < run.values.size(); ++f) values[data.factor_names[f]] = run.values[f];
    nlohmann::json row = {{"eval_id", i}, {"run_order", run.run_order},
                          {"standard_order", run.standard_order}, {"replicate", run.replicate},
                          {"block", run.block}, {"values", values}};
    if (it == results.by_id.end() || it->second->status != "ok") {
      row["status"] = it == results.by_id.end() ? "missing" : it->second->status;
      excluded.push_back(i);
      runs.push_back(row);
      continue;
    }
    nlohmann::json responses = nlohmann::json::object();
    for (size_t j = 0; j < plan.objectives.size(); ++j) {
      responses[plan.objectives[j].name] = it->second->objectives[j];
    }
    row["status"] = "ok";
    row["responses"] = responses;
    runs.push_back(row);
    data.factors.push_back(run.values);
    if (blocked) data.blocks.push_back(std::to_string(run.block));
    used.push_back(it->second);
  }

  nlohmann::json fits = nlohmann::json::array();
  std::vector<analysis::DoeFit> fitted;
  fitted.reserve(plan.objectives.size());
  for (size_t j = 0; j < plan.objectives.size(); ++j) {
    data.response.clear();
    for (const auto* e : used) data.response.push_back(e->objectives[j]);
    auto fit = analysis::AnalyzeDoe(data, doe.analysis);
    if (!fit.ok()) {
      return absl::Status(fit.status().code(), absl::StrCat("response ", plan.objectives[j].name,
                                                            ": ", fit.status().message()));
    }
    fits.push_back(analysis::DoeFitToJson(*fit, plan.objectives[j].name));
    fitted.push_back(std::move(*fit));
  }
  nlohmann::json out = {{"design", analysis::DesignToJson(doe.design)}, {"responses", fits},
                        {"runs", runs}, {"excluded", excluded}, {"optimum", nullptr}};
  if (!doe.goals.empty()) {
    std::vector<analysis::ResponseGoal> goals;
    for (const auto& g : doe.goals) {
      analysis::ResponseGoal goal;
      goal.name = plan.objectives[g.objective].name;
      goal.fit = &fitted[g.objective];
      goal.goal = g.goal;
      goal.lower = g.lower;
      goal.target = g.target;
      goal.upper = g.upper;
      goal.importance = g.importance;
      goals.push_back(goal);
    }
    SPRUNG_ASSIGN_OR_RETURN(analysis::ResponseOptimum optimum, analysis::OptimizeResponses(goals));
    out["optimum"] = analysis::OptimumToJson(optimum, fitted[0]);
    nlohmann::json names = nlohmann::json::array();
    for (const auto& g : goals) names.push_back(g.name);
    out["optimum"]["responses"] = names;
  }
  return out;
}

}  // namespace sprung::coordinator
