// The one back-off loop of a running study: a store write is tried again while PostgreSQL is
// unreachable (UNAVAILABLE, and ABORTED for a commit transaction that lost a serialisation
// race), with a delay that starts at `initial` and doubles up to `max`. Any other error, and
// any success, ends the loop at once. The study's runner decides when to stop trying
// (`give_up`, asked before every sleep and after it) and what a watcher sees meanwhile.
#ifndef SPRUNG_COORDINATOR_STUDY_STORE_RETRY_H_
#define SPRUNG_COORDINATOR_STUDY_STORE_RETRY_H_

#include <chrono>
#include <functional>
#include <optional>

#include "absl/status/status.h"

namespace sprung::coordinator {

struct RetryRules {
  std::chrono::milliseconds initial{200};
  std::chrono::milliseconds max{5000};
  bool retry_aborted = false;
  // Sleeps for the delay; may return early (the study is stopping).
  std::function<void(std::chrono::milliseconds)> sleep;
  // Given the last transient failure: the status to return instead of trying again, or none.
  // Empty: never gives up.
  std::function<std::optional<absl::Status>(const absl::Status& failure)> give_up;
  std::function<void(const absl::Status& failure)> on_first_failure;  // may be empty
  std::function<void()> on_recovered;  // success after a failure; may be empty
};

// Calls `attempt` until it succeeds, fails for good, or `rules.give_up` says to stop.
// REQUIRES: rules.sleep is set.
absl::Status RetryWhileUnavailable(const std::function<absl::Status()>& attempt,
                                   const RetryRules& rules);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STORE_RETRY_H_
