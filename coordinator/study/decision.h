// TOPSIS over stored evaluations: the decision matrix is built from each design's metrics
// (objectives, constraints and extra metrics are all metrics) or parameters, ranked with
// analysis::Topsis, and written as the JSON that is stored with the study.
#ifndef SPRUNG_COORDINATOR_STUDY_DECISION_H_
#define SPRUNG_COORDINATOR_STUDY_DECISION_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/analysis/topsis.h"
#include "coordinator/study/study_kinds.h"
#include "nlohmann/json.hpp"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct DecisionOutcome {
  analysis::TopsisResult result;
  std::vector<const storage::EvaluationRecord*> designs;  // matrix rows (borrowed)
  analysis::Matrix matrix;
  nlohmann::json json;  // TopsisToJson (alternatives named by eval id) + "eval_ids", "pick"
};

// The successful evaluations among `candidates` (ok status, not filtered out by the sweep
// axis) are ranked. FAILED_PRECONDITION when none is left; INVALID_ARGUMENT naming the
// criterion when a design lacks it, or as Topsis's.
absl::StatusOr<DecisionOutcome> RunDecision(const DecisionDef& decision,
                                            const std::vector<storage::EvaluationRecord>& candidates);

// The value of `name` for a design: its metric, else its parameter.
const double* DesignValue(const storage::EvaluationRecord& design, const std::string& name);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_DECISION_H_
