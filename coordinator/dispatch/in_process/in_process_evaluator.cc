#include "coordinator/dispatch/in_process/in_process_evaluator.h"

#include <algorithm>
#include <thread>

#include "worker/sim/evaluate.h"

namespace sprung::coordinator {

InProcessEvaluator::InProcessEvaluator(int threads) : threads_(std::max(1, threads)) {}

std::shared_ptr<const sim::PreparedRequest> InProcessEvaluator::PrepareOnce(
    const EvaluationJob& job, absl::Status* error) {
  {
    absl::MutexLock lock(&mu_);
    if (last_input_ == job.input && last_plan_ != nullptr) return last_plan_;
  }
  auto prepared = sim::Prepare(*job.input);
  if (!prepared.ok()) {
    *error = prepared.status();
    return nullptr;
  }
  std::shared_ptr<const sim::PreparedRequest> plan = *std::move(prepared);
  absl::MutexLock lock(&mu_);
  last_input_ = job.input;
  last_plan_ = plan;
  return plan;
}

absl::StatusOr<std::vector<Outcome>> InProcessEvaluator::Evaluate(
    const EvaluationJob& job, const std::vector<sim::Candidate>& candidates,
    const EvaluateControl& control) {
  absl::Status error;
  const std::shared_ptr<const sim::PreparedRequest> prepared = PrepareOnce(job, &error);
  if (prepared == nullptr) return error;
  std::vector<Outcome> out(candidates.size());
  std::atomic<size_t> next{0};
  // Each thread takes the next unclaimed candidate; results land in their own slot, so the
  // order of completion never shows in the output.
  auto work = [&] {
    for (size_t i = next++; i < candidates.size(); i = next++) {
      if (control.cancelled != nullptr && control.cancelled->load()) return;
      out[i].result = prepared->Evaluate(candidates[i]);
      out[i].worker = "in-process";
    }
  };
  const int n = std::min<int>(threads_, static_cast<int>(candidates.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (control.cancelled != nullptr && control.cancelled->load()) {
    return absl::CancelledError("evaluation cancelled");
  }
  return out;
}

}  // namespace sprung::coordinator
