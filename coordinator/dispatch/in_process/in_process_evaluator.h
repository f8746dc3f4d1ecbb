// InProcessEvaluator: evaluates candidates with worker/sim on a fixed set of threads in this
// process. Thread-safe. Used by unit tests of the study layer and to measure what the gRPC
// service costs on top of the simulation itself.
#ifndef SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_IN_PROCESS_EVALUATOR_H_
#define SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_IN_PROCESS_EVALUATOR_H_

#include <memory>

#include "absl/synchronization/mutex.h"
#include "coordinator/dispatch/evaluator.h"
#include "worker/sim/evaluate.h"

namespace sprung::coordinator {

class InProcessEvaluator : public Evaluator {
 public:
  // threads >= 1: candidates of one call are spread over that many threads.
  explicit InProcessEvaluator(int threads = 1);

  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& candidates,
                                                const EvaluateControl& control) override;

 private:
  // The input a study sends with every call, prepared once: the last job's input (held, so its
  // address cannot be reused) and its plan. Like the worker's PreparedCache, this keeps
  // Prepare (road synthesis) out of every batch after the first.
  std::shared_ptr<const sim::PreparedRequest> PrepareOnce(const EvaluationJob& job,
                                                          absl::Status* error);

  int threads_;
  absl::Mutex mu_;
  std::shared_ptr<const sim::EvaluateInput> last_input_ ABSL_GUARDED_BY(mu_);
  std::shared_ptr<const sim::PreparedRequest> last_plan_ ABSL_GUARDED_BY(mu_);
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_IN_PROCESS_EVALUATOR_H_
