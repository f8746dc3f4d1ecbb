// Where the binaries under test are: $SPRUNG_BUILD_DIR and $SPRUNG_SOURCE_DIR when set, else
// the build and source trees this support library was compiled for. Thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_BINARIES_H_
#define SPRUNG_TESTS_SUPPORT_BINARIES_H_

#include <string>

#include "absl/status/statusor.h"

namespace sprung::testing {

// $SPRUNG_BUILD_DIR / $SPRUNG_SOURCE_DIR, or the compiled-in trees.
absl::StatusOr<std::string> BuildDir();
absl::StatusOr<std::string> SourceDir();

// $SPRUNG_BUILD_DIR/<relative>, checked to be an executable file (NOT_FOUND otherwise).
absl::StatusOr<std::string> BuiltBinary(const std::string& relative);

absl::StatusOr<std::string> WorkerBinary();  // worker/sprung-worker
absl::StatusOr<std::string> CliBinary();     // cli/sprung

// What `<relative> --version` prints (one line, with its newline); an error when the binary
// is missing, does not exit 0 within 30 s.
absl::StatusOr<std::string> VersionOutput(const std::string& relative);

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_BINARIES_H_
