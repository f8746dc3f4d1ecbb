#include "storage/study_store.h"

#include <array>
#include <utility>

namespace sprung::storage {
namespace {

// The one table of state names; the database's CHECK constraint (migration 001) lists the same.
constexpr std::array<std::pair<StudyState, const char*>, 6> kStateNames = {{
    {StudyState::kPending, "pending"},
    {StudyState::kRunning, "running"},
    {StudyState::kWaiting, "waiting"},
    {StudyState::kCompleted, "completed"},
    {StudyState::kFailed, "failed"},
    {StudyState::kCancelled, "cancelled"},
}};

}  // namespace

const char* StudyStateName(StudyState state) {
  for (const auto& [value, name] : kStateNames) {
    if (value == state) return name;
  }
  return "unknown";
}

absl::StatusOr<StudyState> ParseStudyState(const std::string& name) {
  for (const auto& [value, text] : kStateNames) {
    if (name == text) return value;
  }
  return absl::InvalidArgumentError("unknown study state \"" + name + "\"");
}

}  // namespace sprung::storage
