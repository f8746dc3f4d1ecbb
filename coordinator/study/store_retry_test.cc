#include "coordinator/study/store_retry.h"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <vector>

namespace sprung::coordinator {
namespace {

using std::chrono::milliseconds;

// A write that fails with `failures` in turn, then succeeds.
struct ScriptedWrite {
  std::vector<absl::Status> failures;
  int calls = 0;
  absl::Status operator()() {
    const size_t i = static_cast<size_t>(calls++);
    return i < failures.size() ? failures[i] : absl::OkStatus();
  }
};

RetryRules Recording(std::vector<milliseconds>* slept) {
  RetryRules rules;
  rules.initial = milliseconds(100);
  rules.max = milliseconds(350);
  rules.sleep = [slept](milliseconds d) { slept->push_back(d); };
  return rules;
}

TEST(StoreRetryTest, RetriesUnavailableWithDoublingDelayUpToTheCap) {
  std::vector<milliseconds> slept;
  ScriptedWrite write{{absl::UnavailableError("a"), absl::UnavailableError("b"),
                       absl::UnavailableError("c"), absl::UnavailableError("d")}};
  int first = 0, recovered = 0;
  RetryRules rules = Recording(&slept);
  rules.on_first_failure = [&](const absl::Status&) { ++first; };
  rules.on_recovered = [&] { ++recovered; };
  EXPECT_TRUE(RetryWhileUnavailable(std::ref(write), rules).ok());
  EXPECT_EQ(write.calls, 5);
  EXPECT_EQ(slept, (std::vector<milliseconds>{milliseconds(100), milliseconds(200),
                                              milliseconds(350), milliseconds(350)}));
  EXPECT_EQ(first, 1);
  EXPECT_EQ(recovered, 1);
}

TEST(StoreRetryTest, OtherErrorsAndAbortedWithoutTheRuleEndAtOnce) {
  std::vector<milliseconds> slept;
  ScriptedWrite invalid{{absl::InvalidArgumentError("bad row")}};
  EXPECT_EQ(RetryWhileUnavailable(std::ref(invalid), Recording(&slept)).code(),
            absl::StatusCode::kInvalidArgument);
  ScriptedWrite aborted{{absl::AbortedError("serialisation")}};
  EXPECT_EQ(RetryWhileUnavailable(std::ref(aborted), Recording(&slept)).code(),
            absl::StatusCode::kAborted);
  EXPECT_TRUE(slept.empty());

  RetryRules rules = Recording(&slept);
  rules.retry_aborted = true;
  ScriptedWrite retried{{absl::AbortedError("serialisation")}};
  EXPECT_TRUE(RetryWhileUnavailable(std::ref(retried), rules).ok());
  EXPECT_EQ(retried.calls, 2);
}

TEST(StoreRetryTest, GiveUpIsAskedBeforeAndAfterEverySleep) {
  std::vector<milliseconds> slept;
  ScriptedWrite write{std::vector<absl::Status>(10, absl::UnavailableError("down"))};
  RetryRules rules = Recording(&slept);
  int asked = 0;
  rules.give_up = [&](const absl::Status& failure) -> std::optional<absl::Status> {
    // Stop after the first sleep, with the caller's own status.
    if (++asked == 2) return absl::CancelledError(std::string(failure.message()));
    return std::nullopt;
  };
  absl::Status s = RetryWhileUnavailable(std::ref(write), rules);
  EXPECT_EQ(s.code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(s.message(), "down");
  EXPECT_EQ(write.calls, 1);
  EXPECT_EQ(slept.size(), 1u);
}

}  // namespace
}  // namespace sprung::coordinator
