#include "coordinator/study/store_retry.h"

#include <algorithm>

namespace sprung::coordinator {

absl::Status RetryWhileUnavailable(const std::function<absl::Status()>& attempt,
                                   const RetryRules& rules) {
  auto delay = rules.initial;
  bool failed = false;
  for (;;) {
    absl::Status s = attempt();
    if (s.ok()) {
      if (failed && rules.on_recovered) rules.on_recovered();
      return s;
    }
    const bool transient = absl::IsUnavailable(s) || (rules.retry_aborted && absl::IsAborted(s));
    if (!transient) return s;
    if (rules.give_up) {
      if (std::optional<absl::Status> stop = rules.give_up(s)) return *stop;
    }
    if (!failed) {
      failed = true;
      if (rules.on_first_failure) rules.on_first_failure(s);
    }
    rules.sleep(delay);
    if (rules.give_up) {
      if (std::optional<absl::Status> stop = rules.give_up(s)) return *stop;
    }
    delay = std::min(delay * 2, rules.max);
  }
}

}  // namespace sprung::coordinator
