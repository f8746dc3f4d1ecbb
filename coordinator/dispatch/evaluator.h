// Evaluator: the seam between a study and whatever simulates its candidates. InProcessEvaluator
// (in_process/) runs worker/sim in this process (tests, overhead measurements); GrpcEvaluator
// (grpc/) sends batches to a pool of sprung-worker processes. This header is its own target,
// sprung_evaluator, so a library that only calls an Evaluator links neither implementation. Implementations are thread-safe: several studies call
// Evaluate concurrently and share the evaluator fairly.
#ifndef SPRUNG_COORDINATOR_DISPATCH_EVALUATOR_H_
#define SPRUNG_COORDINATOR_DISPATCH_EVALUATOR_H_

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator {

// What every candidate of a study is evaluated against. Shared, immutable once built.
struct EvaluationJob {
  std::string study_id;  // for fair sharing and logs
  std::shared_ptr<const sim::EvaluateInput> input;
};

// The result of one candidate, with where it ran.
struct Outcome {
  sim::CandidateResult result;
  std::string worker;
};

struct EvaluateControl {
  // Candidates per worker call; 0: sized by the evaluator to the study's simulation cost
  // (GrpcEvaluator: batch_size.h). The in-process evaluator does not batch.
  int batch_size = 0;
  // Set by the caller to abandon the call (the study was cancelled); Evaluate then returns
  // CANCELLED promptly. May be null.
  const std::atomic<bool>* cancelled = nullptr;
  // Told when the evaluator starts or stops waiting for an unreachable pool
  // (waiting, reason). May be empty. Called from the evaluating thread.
  std::function<void(bool, const std::string&)> on_waiting;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Evaluates every candidate and returns one Outcome per candidate, in candidate order.
  // A candidate that fails is an Outcome with a failed status, not an error. Errors:
  // INVALID_ARGUMENT when the job itself is refused (no candidate can run), CANCELLED when
  // control.cancelled was set. Transient failures (a worker dying, deadlines) are retried on
  // other workers; an unreachable pool is waited for (reported through on_waiting).
  virtual absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                        const std::vector<sim::Candidate>& candidates,
                                                        const EvaluateControl& control) = 0;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_DISPATCH_EVALUATOR_H_
