#include "coordinator/study/warm_start.h"

#include <algorithm>

#include "common/status_macros.h"
#include "coordinator/study/scoring.h"

namespace sprung::coordinator {

absl::StatusOr<PriorPoints> LoadWarmStart(storage::StudyStore& store, const StudyPlan& plan,
                                          const std::vector<std::string>& studies,
                                          const ObjectiveScaling& scaling) {
  PriorPoints prior;
  for (const std::string& id : studies) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<storage::EvaluationRecord> records,
                            store.ListEvaluations(id, {}));
    std::sort(records.begin(), records.end(),
              [](const auto& a, const auto& b) { return a.eval_id < b.eval_id; });
    for (const storage::EvaluationRecord& rec : records) {
      std::vector<double> x;
      for (const Variable& v : plan.problem.variables) {
        const auto it = rec.params.find(v.name);
        if (it == rec.params.end() || !(it->second >= v.lower && it->second <= v.upper)) break;
        x.push_back(it->second);
      }
      if (x.size() != plan.problem.variables.size()) continue;
      PointResult result;
      result.ok = false;
      if (rec.status == "ok") result = ScoreMetrics(plan, scaling, rec.metrics).result;
      prior.emplace_back(std::move(x), std::move(result));
    }
  }
  return prior;
}

}  // namespace sprung::coordinator
