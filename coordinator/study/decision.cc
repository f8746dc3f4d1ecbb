#include "coordinator/study/decision.h"

#include "absl/strings/str_cat.h"
#include "coordinator/analysis/analysis_json.h"

namespace sprung::coordinator {

const double* DesignValue(const storage::EvaluationRecord& design, const std::string& name) {
  if (auto it = design.metrics.find(name); it != design.metrics.end()) return &it->second;
  if (auto it = design.params.find(name); it != design.params.end()) return &it->second;
  return nullptr;
}

absl::StatusOr<DecisionOutcome> RunDecision(
    const DecisionDef& decision, const std::vector<storage::EvaluationRecord>& candidates) {
  DecisionOutcome out;
  std::vector<std::string> names;
  for (const auto& e : candidates) {
    if (e.status != "ok") continue;
    if (decision.sweep_axis >= 0 && e.island != decision.sweep_axis) continue;
    std::vector<double> row;
    for (size_t j = 0; j < decision.criteria.size(); ++j) {
      const double* v = DesignValue(e, decision.criteria[j].name);
      if (v == nullptr) {
        return absl::InvalidArgumentError(
            absl::StrCat("decision.criteria[", j, "]: evaluation ", e.eval_id, " has no '",
                         decision.criteria[j].name, "'"));
      }
      row.push_back(*v);
    }
    out.matrix.push_back(std::move(row));
    out.designs.push_back(&e);
    names.push_back(std::to_string(e.eval_id));
  }
  if (out.designs.empty()) {
    return absl::FailedPreconditionError("decision: no successful design to rank");
  }
  auto result = analysis::Topsis(out.matrix, decision.criteria, decision.options);
  if (!result.ok()) {
    return absl::Status(result.status().code(),
                        absl::StrCat("decision: ", result.status().message()));
  }
  out.result = std::move(*result);
  out.json = analysis::TopsisToJson(out.result, decision.criteria, names,
                                    decision.options.weighting);
  nlohmann::json ids = nlohmann::json::array();
  for (const auto* d : out.designs) ids.push_back(d->eval_id);
  out.json["eval_ids"] = ids;
  const storage::EvaluationRecord& pick = *out.designs[out.result.order[0]];
  nlohmann::json criteria = nlohmann::json::object();
  for (size_t j = 0; j < decision.criteria.size(); ++j) {
    criteria[decision.criteria[j].name] = out.matrix[out.result.order[0]][j];
  }
  out.json["pick"] = {{"eval_id", pick.eval_id},
                      {"params", pick.params},
                      {"criteria", criteria},
                      {"closeness", out.result.closeness[out.result.order[0]]}};
  if (!decision.sweep_parameter.empty()) out.json["sweep_parameter"] = decision.sweep_parameter;
  out.json["source"] = decision.from_front ? "front" : "evaluations";
  return out;
}

}  // namespace sprung::coordinator
