#include "worker/service/in_process.h"

#include <exception>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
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
                                 const v1::Candidate& candidate,
                                 const sim::ScenarioObserver& on_scenario) {
  try {
    return ToProto(prepared.Evaluate(ToSim(candidate), on_scenario));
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
    const std::function<void(int candidates_done, int scenarios_done)>& on_progress) {
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::PreparedRequest> prepared,
                          PrepareRequest(request, limits));
  v1::EvaluateResponse response;
  for (const v1::Candidate& candidate : request.candidates()) {
    const int done = response.evaluations_size();
    sim::ScenarioObserver on_scenario;
    if (on_progress) on_scenario = [&](int scenarios) { on_progress(done, scenarios); };
    *response.add_evaluations() = EvaluateCandidate(*prepared, candidate, on_scenario);
    if (on_progress) on_progress(response.evaluations_size(), 0);
  }
  return response;
}

}  // namespace sprung::worker
