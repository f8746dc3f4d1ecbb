// The "validation" analysis: the cab-matching paper's Tables 12-14 (docs/references.md, 002), the
// nominal design against the chosen designs on every validation scenario, with the checks.
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/study/fenced_writes.h"
#include "coordinator/study/decision.h"
#include "coordinator/study/study_reports.h"

namespace sprung::coordinator {
namespace {

constexpr size_t kMaxDesigns = 50;

// The designs to validate, as stored evaluations (borrowed from `results`).
absl::StatusOr<std::vector<const storage::EvaluationRecord*>> ChooseDesigns(
    const FinishContext& context, const StoredResults& results, nlohmann::json* decision) {
  const StudyPlan& plan = *context.plan;
  const ValidationDef& v = *plan.validation;
  std::vector<const storage::EvaluationRecord*> chosen;
  if (v.designs == ValidationDef::Designs::kTopsis) {
    const DecisionDef& d = *v.decision;
    SPRUNG_ASSIGN_OR_RETURN(DecisionOutcome outcome,
                            RunDecision(d, d.from_front ? results.front : results.evaluations));
    *decision = outcome.json;
    SPRUNG_RETURN_IF_ERROR(SaveRunDecision(*context.store, plan.study_id, context.lease,
                                           "topsis", d.spec_json, outcome.json.dump()));
    chosen.push_back(results.by_id.at(outcome.designs[outcome.result.order[0]]->eval_id));
    return chosen;
  }
  for (const auto& e : results.front) {
    if (chosen.size() < kMaxDesigns) chosen.push_back(results.by_id.at(e.eval_id));
  }
  // BEST of a multi-objective search: the front member with the least weighted sum of the
  // objectives as the algorithm saw them. A weighting study's front is already its optima.
  if (v.designs == ValidationDef::Designs::kBest && !plan.weighting() && chosen.size() > 1) {
    const storage::EvaluationRecord* best = nullptr;
    double best_value = std::numeric_limits<double>::infinity();
    for (const auto* e : chosen) {
      double s = 0;
      for (size_t i = 0; i < plan.objectives.size(); ++i) {
        s += plan.objectives[i].weight * context.scaling.ToAlgorithm(i, e->objectives[i]);
      }
      if (s < best_value) best_value = s, best = e;
    }
    chosen = {best};
  }
  if (chosen.empty()) return absl::FailedPreconditionError("no design on the front to validate");
  return chosen;
}

}  // namespace

absl::StatusOr<nlohmann::json> ValidationReport(const FinishContext& context,
                                                const StoredResults& results) {
  const ValidationDef& v = *context.plan->validation;
  nlohmann::json decision = nullptr;
  SPRUNG_ASSIGN_OR_RETURN(auto designs, ChooseDesigns(context, results, &decision));

  std::vector<sim::Candidate> candidates = {{"nominal", {}}};
  nlohmann::json design_list = nlohmann::json::array({{{"label", "nominal"}, {"eval_id", nullptr}}});
  for (const auto* d : designs) {
    candidates.push_back({std::to_string(d->eval_id), d->params});
    design_list.push_back({{"label", absl::StrCat("eval ", d->eval_id)},
                           {"eval_id", d->eval_id},
                           {"params", d->params}});
  }
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : v.checks) {
    checks.push_back({{"name", c.name}, {"op", c.less_equal ? "<=" : ">="}, {"bound", c.bound}});
  }

  nlohmann::json per_scenario = nlohmann::json::array(), table = nlohmann::json::array();
  bool all_pass = true;
  for (size_t s = 0; s < v.inputs.size(); ++s) {
    SPRUNG_ASSIGN_OR_RETURN(auto outcomes, EvaluateExtra(context, v.inputs[s], candidates));
    nlohmann::json rows = nlohmann::json::array();
    for (size_t d = 0; d < outcomes.size(); ++d) {
      const sim::CandidateResult& r = outcomes[d].result;
      nlohmann::json row = {{"design", d}, {"metrics", r.metrics}};
      row["status"] = r.status == sim::EvaluationStatus::kOk ? "ok" : "failed";
      if (!r.message.empty()) row["error"] = r.message;
      nlohmann::json passes = nlohmann::json::object();
      bool pass = r.status == sim::EvaluationStatus::kOk;
      for (const auto& c : v.checks) {
        auto it = r.metrics.find(c.name);
        const bool ok = it != r.metrics.end() && std::isfinite(it->second) &&
                        (c.less_equal ? it->second <= c.bound : it->second >= c.bound);
        passes[c.name] = {{"value", it == r.metrics.end() ? nlohmann::json(nullptr)
                                                          : nlohmann::json(it->second)},
                          {"pass", ok}};
        pass = pass && ok;
      }
      row["checks"] = passes;
      row["all_checks_pass"] = pass;
      if (d > 0) all_pass = all_pass && pass;
      rows.push_back(row);
    }
    per_scenario.push_back({{"scenario", v.scenario_names[s]}, {"designs", rows}});
    std::vector<std::string> names = v.metric_names;
    for (const auto& c : v.checks) names.push_back(c.name);
    for (const auto& name : names) {
      auto value = [&](size_t d) -> nlohmann::json {
        auto it = outcomes[d].result.metrics.find(name);
        return it == outcomes[d].result.metrics.end() ? nlohmann::json(nullptr)
                                                       : nlohmann::json(it->second);
      };
      nlohmann::json values = nlohmann::json::array(), change = nlohmann::json::array();
      const nlohmann::json nominal = value(0);
      for (size_t d = 1; d < outcomes.size(); ++d) {
        const nlohmann::json x = value(d);
        values.push_back(x);
        if (x.is_number() && nominal.is_number() && nominal.get<double>() != 0.0) {
          change.push_back(100.0 * (x.get<double>() - nominal.get<double>()) /
                           std::fabs(nominal.get<double>()));
        } else {
          change.push_back(nullptr);
        }
      }
      table.push_back({{"scenario", v.scenario_names[s]}, {"metric", name},
                       {"nominal", nominal}, {"designs", values}, {"change_percent", change}});
    }
  }
  return nlohmann::json{{"designs", design_list}, {"scenarios", v.scenario_names},
                        {"metrics", v.metric_names}, {"checks", checks},
                        {"results", per_scenario}, {"table", table},
                        {"all_designs_pass", all_pass}, {"decision", decision}};
}

}  // namespace sprung::coordinator
