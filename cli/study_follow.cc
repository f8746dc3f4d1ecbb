#include "cli/study_follow.h"

#include "absl/time/time.h"
#include "cli/study_output.h"
#include "proto/json/study_json.h"

namespace sprung::cli {
namespace {

constexpr absl::Duration kWatchTimeout = absl::Hours(24 * 7);

}  // namespace

absl::StatusOr<v1::ProgressEvent> FollowStudy(StudiesClient& client, const std::string& id,
                                              const FollowOutput& output) {
  v1::ProgressEvent last;
  std::ostream* out = output.out;
  absl::Status s = client.Watch(id, kWatchTimeout, [&](const v1::ProgressEvent& e) {
    last = e;
    if (out == nullptr) return;
    if (output.json) {
      *out << study_json::ProgressToJson(e).dump() << std::endl;
    } else if (output.live) {
      *out << "\r\033[K" << ProgressLine(e) << std::flush;
    } else {
      *out << ProgressLine(e) << std::endl;
    }
  });
  if (out != nullptr && output.live) *out << "\n";
  if (!s.ok()) return s;
  return last;
}

}  // namespace sprung::cli
