// The analyses of study_finish.h, one function each (weighting_report.cc, doe_report.cc,
// sweep_report.cc, validation_report.cc). Internal to coordinator/study.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_REPORTS_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_REPORTS_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/study/study_finish.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

// What every report reads: the stored evaluations (by id) and the latest front.
struct StoredResults {
  std::vector<storage::EvaluationRecord> evaluations;
  std::map<int64_t, const storage::EvaluationRecord*> by_id;
  std::vector<storage::EvaluationRecord> front;
};

// Evaluates `candidates` against `input` on the study's evaluator.
absl::StatusOr<std::vector<Outcome>> EvaluateExtra(const FinishContext& context,
                                                  std::shared_ptr<const sim::EvaluateInput> input,
                                                  const std::vector<sim::Candidate>& candidates);

absl::StatusOr<nlohmann::json> WeightingReport(const FinishContext& context,
                                               const StoredResults& results);
absl::StatusOr<nlohmann::json> DoeReport(const FinishContext& context,
                                         const StoredResults& results);
// Saves the sweep's decisions (one per axis) before returning the table.
absl::StatusOr<nlohmann::json> SweepReport(const FinishContext& context,
                                           const StoredResults& results);
absl::StatusOr<nlohmann::json> ValidationReport(const FinishContext& context,
                                                const StoredResults& results);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_REPORTS_H_
