// Synchronous evaluation of a whole EvaluateRequest in the calling thread: what the Simulator
// service does, minus gRPC and the thread pool. The CLI's `simulate` verb and in-process
// evaluators use it so that local and remote results come from the same code.
// Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SERVICE_IN_PROCESS_H_
#define SPRUNG_WORKER_SERVICE_IN_PROCESS_H_

#include <functional>
#include <memory>

#include "absl/status/statusor.h"
#include "sprung/v1/simulator.pb.h"
#include "worker/sim/evaluate.h"

namespace sprung::worker {

// sim::Prepare behind a guard: a malformed request is INVALID_ARGUMENT naming the field;
// an exception escaping the sim library (a bug, or bad_alloc) becomes INTERNAL instead of
// taking the process down.
absl::StatusOr<std::unique_ptr<sim::PreparedRequest>> PrepareRequest(
    const v1::EvaluateRequest& request, const sim::Limits& limits);

// One candidate, with the same guard: an exception becomes a FAILED evaluation.
// `on_scenario` (may be empty) is told the scenarios done after each.
v1::Evaluation EvaluateCandidate(const sim::PreparedRequest& prepared,
                                 const v1::Candidate& candidate,
                                 const sim::ScenarioObserver& on_scenario = {});

// Prepares `request` and evaluates its candidates in order. `response.worker` is left empty.
// `on_progress` (may be empty) is told the candidates done and the scenarios done of the one
// being evaluated, after each scenario and after each candidate.
absl::StatusOr<v1::EvaluateResponse> EvaluateInProcess(
    const v1::EvaluateRequest& request, const sim::Limits& limits = {},
    const std::function<void(int candidates_done, int scenarios_done)>& on_progress = {});

}  // namespace sprung::worker

#endif  // SPRUNG_WORKER_SERVICE_IN_PROCESS_H_
