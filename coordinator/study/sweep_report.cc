// The "sweep" analysis: the sports-car study's table (docs/references.md, 004), one row per
// candidate, and its TOPSIS decisions.
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/study/fenced_writes.h"
#include "coordinator/study/decision.h"
#include "coordinator/study/study_reports.h"

namespace sprung::coordinator {

absl::StatusOr<nlohmann::json> SweepReport(const FinishContext& context,
                                           const StoredResults& results) {
  const StudyPlan& plan = *context.plan;
  const SweepDef& sweep = *plan.sweep();
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < sweep.candidates.size(); ++i) {
    const analysis::SweepCandidate& c = sweep.candidates[i];
    nlohmann::json row = {{"eval_id", i}, {"axis", c.axis}, {"parameter", c.parameter},
                          {"value", c.value}, {"params", c.parameters}};
    auto it = results.by_id.find(static_cast<int64_t>(i));
    if (it == results.by_id.end()) {
      row["status"] = "missing";
    } else {
      row["status"] = it->second->status;
      row["metrics"] = it->second->metrics;
      if (!it->second->error.empty()) row["error"] = it->second->error;
    }
    rows.push_back(row);
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : sweep.axes) {
    axes.push_back({{"parameter", a.parameter}, {"values", analysis::SweepValues(a)},
                    {"hold", a.hold}});
  }
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : plan.input->metrics) metrics.push_back(m.name);
  nlohmann::json out = {{"axes", axes}, {"metrics", metrics}, {"rows", rows}};

  nlohmann::json decisions = nlohmann::json::array();
  if (sweep.decision) {
    for (int a = 0; a < static_cast<int>(sweep.axes.size()); ++a) {
      if (sweep.decision->sweep_axis >= 0 && sweep.decision->sweep_axis != a) continue;
      DecisionDef d = *sweep.decision;
      d.sweep_axis = a;
      d.sweep_parameter = sweep.axes[a].parameter;
      d.from_front = false;
      SPRUNG_ASSIGN_OR_RETURN(DecisionOutcome outcome, RunDecision(d, results.evaluations));
      nlohmann::json spec = nlohmann::json::parse(d.spec_json);
      spec["sweep_parameter"] = d.sweep_parameter;
      SPRUNG_RETURN_IF_ERROR(SaveRunDecision(*context.store, plan.study_id, context.lease,
                                             "topsis", spec.dump(), outcome.json.dump()));
      const auto& pick = *outcome.designs[outcome.result.order[0]];
      decisions.push_back({{"parameter", d.sweep_parameter},
                           {"eval_id", pick.eval_id},
                           {"value", pick.params.at(d.sweep_parameter)},
                           {"closeness", outcome.result.closeness[outcome.result.order[0]]},
                           {"weights", outcome.result.weights}});
    }
  }
  out["decisions"] = decisions;
  return out;
}

}  // namespace sprung::coordinator
