// InProcessEvaluator: evaluates candidates with worker/sim on a fixed set of threads in this
// process. Thread-safe. Used by unit tests of the study layer and to measure what the gRPC
// service costs on top of the simulation itself.
#ifndef SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_EVALUATOR_H_
#define SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_EVALUATOR_H_

#include "coordinator/dispatch/evaluator.h"

namespace sprung::coordinator {

class InProcessEvaluator : public Evaluator {
 public:
  // threads >= 1: candidates of one call are spread over that many threads.
  explicit InProcessEvaluator(int threads = 1);

  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& candidates,
                                                const EvaluateControl& control) override;

 private:
  int threads_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_DISPATCH_IN_PROCESS_EVALUATOR_H_
