#include "coordinator/study/study_runner.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "coordinator/study/study_driver.h"

namespace sprung::coordinator {

using storage::StudyState;

StudyRunner::StudyRunner(const StudyPlan& plan, storage::StudyStore* store, Evaluator* evaluator,
                         ProgressHub* hub, RunnerOptions options)
    : run_(plan, store, evaluator, hub, options) {}

StudyRunner::~StudyRunner() { Join(); }

void StudyRunner::Start() { thread_ = std::thread([this] { Run(); }); }

void StudyRunner::Join() {
  if (thread_.joinable()) thread_.join();
}

void StudyRunner::Run() {
  run_.MarkStarted();
  absl::Status s = MakeStudyDriver(run_.plan())->Run(run_);
  if (run_.Abandoned()) {
    finished_ = true;
    return;
  }
  StudyState final_state = StudyState::kCompleted;
  std::string message = "completed";
  if (run_.Cancelled()) {
    final_state = StudyState::kCancelled;
    message = "cancelled by request";
  } else if (!s.ok()) {
    final_state = StudyState::kFailed;
    message = std::string(s.message());
  }
  absl::Status st = run_.SetState(final_state, message);
  if (!st.ok() && !run_.Abandoned()) {
    message += absl::StrCat(" (state not stored: ", st.message(), ")");
  }
  run_.Publish(final_state, message);
  // At once rather than at the keeper's next round: a study that ended no longer counts in
  // this replica's load when new studies are placed.
  run_.ReleaseLease();
  finished_ = true;
}

}  // namespace sprung::coordinator
