#include "worker/service/in_process.h"

#include <exception>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "worker/service/convert.h"

namespace sprung::worker {

absl::StatusOr<std::unique_ptr<sim::PreparedRequest>> PrepareRequest(
    const v1::EvaluateRequest& request, const sim::Limits& limits) {
  try {
    return sim::Prepare(ToSimInput(request), limits);
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("preparing the request: ", e.what()));
  }
}

v1::Evaluation EvaluateCandidate(const sim::PreparedRequest& prepared,
                                 const v1::Candidate& candidate) {
  try {
    return ToProto(prepared.Evaluate(ToSim(candidate)));
  } catch (const std::exception& e) {
    v1::Evaluation failed;
    failed.set_candidate_id(candidate.id());
    failed.set_status(v1::Evaluation::FAILED);
    failed.set_message(absl::StrCat("simulation raised an exception: ", e.what()));
    return failed;
  }
}

absl::StatusOr<v1::EvaluateResponse> EvaluateInProcess(
    const v1::EvaluateRequest& request, const sim::Limits& limits,
    const std::function<void(int done)>& on_candidate) {
  absl::StatusOr<std::unique_ptr<sim::PreparedRequest>> prepared = PrepareRequest(request, limits);
  if (!prepared.ok()) return prepared.status();
  v1::EvaluateResponse response;
  for (const v1::Candidate& candidate : request.candidates()) {
    *response.add_evaluations() = EvaluateCandidate(**prepared, candidate);
    if (on_candidate) on_candidate(response.evaluations_size());
  }
  return response;
}

}  // namespace sprung::worker
