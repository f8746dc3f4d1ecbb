// Following a study's progress to its end, shared by `sprung submit --watch`, `sprung watch`
// and `sprung identify --coordinator`.
#ifndef SPRUNG_CLI_STUDY_FOLLOW_H_
#define SPRUNG_CLI_STUDY_FOLLOW_H_

#include <ostream>
#include <string>

#include "absl/status/statusor.h"
#include "cli/client/studies_client.h"
#include "sprung/v1/studies.pb.h"

namespace sprung::cli {

struct FollowOutput {
  std::ostream* out = nullptr;  // nullptr: print nothing
  bool json = false;            // JSON lines (study_json::ProgressToJson)
  bool live = false;            // one line rewritten in place (a terminal)
};

// Watches `id` until the stream ends, printing every event as `output` says, and returns the
// last event (a default one when there was none).
absl::StatusOr<v1::ProgressEvent> FollowStudy(StudiesClient& client, const std::string& id,
                                              const FollowOutput& output);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_STUDY_FOLLOW_H_
