// Runs the built `sprung` binary for multi-process tests, with SPRUNG_WORKER and
// SPRUNG_COORDINATOR unset so the test's own flags are the only ones that count. Thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_SPRUNG_CLI_H_
#define SPRUNG_TESTS_SUPPORT_SPRUNG_CLI_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "tests/support/child_process.h"

namespace sprung::testing {

// NOT_FOUND when the binary is not built; DEADLINE_EXCEEDED (after killing it) past `timeout`.
absl::StatusOr<CommandResult> RunSprung(const std::vector<std::string>& args,
                                        absl::Duration timeout = absl::Minutes(5));

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_SPRUNG_CLI_H_
