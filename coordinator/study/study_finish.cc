#include "coordinator/study/study_finish.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/study/fenced_writes.h"
#include "coordinator/study/study_reports.h"

namespace sprung::coordinator {

bool NeedsFinishing(const StudyPlan& plan) {
  return plan.weighting() || plan.doe() || plan.sweep() || plan.validation;
}

absl::StatusOr<std::vector<storage::EvaluationRecord>> LoadEvaluations(
    storage::StudyStore* store, const std::string& study_id) {
  std::vector<storage::EvaluationRecord> all;
  storage::EvaluationFilter filter;
  filter.limit = 5000;
  for (;;) {
    SPRUNG_ASSIGN_OR_RETURN(auto page, store->ListEvaluations(study_id, filter));
    const bool last = static_cast<int64_t>(page.size()) < filter.limit;
    if (!page.empty()) filter.after_eval_id = page.back().eval_id;
    for (auto& e : page) all.push_back(std::move(e));
    if (last) break;
  }
  return all;
}

absl::StatusOr<std::vector<storage::EvaluationRecord>> LoadFront(storage::StudyStore* store,
                                                                const std::string& study_id) {
  SPRUNG_ASSIGN_OR_RETURN(auto front, store->GetFront(study_id, std::nullopt));
  std::vector<storage::EvaluationRecord> out;
  if (!front.has_value()) return out;
  SPRUNG_ASSIGN_OR_RETURN(auto all, LoadEvaluations(store, study_id));
  const std::set<int64_t> ids(front->eval_ids.begin(), front->eval_ids.end());
  for (auto& e : all) {
    if (ids.count(e.eval_id)) out.push_back(std::move(e));
  }
  return out;
}

absl::StatusOr<std::vector<Outcome>> EvaluateExtra(const FinishContext& context,
                                                  std::shared_ptr<const sim::EvaluateInput> input,
                                                  const std::vector<sim::Candidate>& candidates) {
  EvaluateControl control;
  control.batch_size = context.plan->batch_size;
  control.cancelled = context.cancelled;
  EvaluationJob job{context.plan->study_id, std::move(input)};
  return context.evaluator->Evaluate(job, candidates, control);
}

absl::Status FinishStudy(const FinishContext& context) {
  const StudyPlan& plan = *context.plan;
  SPRUNG_ASSIGN_OR_RETURN(auto stored, context.store->ListAnalyses(plan.study_id));
  std::set<std::string> done;
  for (const auto& [kind, json] : stored) done.insert(kind);

  StoredResults results;
  SPRUNG_ASSIGN_OR_RETURN(results.evaluations, LoadEvaluations(context.store, plan.study_id));
  for (const auto& e : results.evaluations) results.by_id[e.eval_id] = &e;
  SPRUNG_ASSIGN_OR_RETURN(results.front, LoadFront(context.store, plan.study_id));

  using Report = absl::StatusOr<nlohmann::json> (*)(const FinishContext&, const StoredResults&);
  const std::vector<std::tuple<bool, const char*, Report>> steps = {
      {plan.weighting() != nullptr, "weighting", WeightingReport},
      {plan.doe() != nullptr, "doe", DoeReport},
      {plan.sweep() != nullptr, "sweep", SweepReport},
      {plan.validation.has_value(), "validation", ValidationReport},
  };
  for (const auto& [wanted, kind, report] : steps) {
    if (!wanted || done.count(kind)) continue;
    if (context.progress) context.progress(absl::StrCat("analysing: ", kind));
    auto json = report(context, results);
    if (!json.ok()) {
      return absl::Status(json.status().code(),
                          absl::StrCat(kind, " analysis: ", json.status().message()));
    }
    SPRUNG_RETURN_IF_ERROR(SaveRunAnalysis(*context.store, plan.study_id, context.lease, kind,
                                           json->dump()));
  }
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
