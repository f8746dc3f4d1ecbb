// The finishing step of the study types that end in an analysis (study_kinds.h): once the
// runner has evaluated and stored every generation, it reads the stored evaluations and front
// back (so a coordinator restarted after the last commit finishes identically) and saves
//   "weighting":  each weight vector's optimum (parameters, objectives raw and normalised,
//                 every metric, fitness) beside the nominal design, with top-mount dynamic
//                 stiffness curves when the model has one;
//   "doe":        the design, one regression/ANOVA per response, the response optimum;
//   "sweep":      the sweep table, and one TOPSIS decision per axis when asked;
//   "validation": nominal against the chosen designs on every validation scenario, with the
//                 checks.
// An analysis already stored under its kind is not computed again (resume after a crash
// between two of them). Called from the runner's thread.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_FINISH_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_FINISH_H_

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/study/objective_scaling.h"
#include "coordinator/study/study_plan.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct FinishContext {
  const StudyPlan* plan = nullptr;
  storage::StudyStore* store = nullptr;
  std::optional<storage::Lease> lease;  // fences the analyses and decisions saved
  Evaluator* evaluator = nullptr;
  const std::atomic<bool>* cancelled = nullptr;
  ObjectiveScaling scaling;  // raw objective values to the algorithm's
  std::function<void(const std::string&)> progress;  // may be empty
};

// True when the plan has anything for FinishStudy to do.
bool NeedsFinishing(const StudyPlan& plan);

absl::Status FinishStudy(const FinishContext& context);

// Every stored evaluation of a study, in eval_id order.
absl::StatusOr<std::vector<storage::EvaluationRecord>> LoadEvaluations(storage::StudyStore* store,
                                                                      const std::string& study_id);

// The stored evaluations of the latest front (empty when none).
absl::StatusOr<std::vector<storage::EvaluationRecord>> LoadFront(storage::StudyStore* store,
                                                                const std::string& study_id);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_FINISH_H_
