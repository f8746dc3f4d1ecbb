#include "tests/support/binaries.h"

#include <unistd.h>

#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "common/status_macros.h"
#include "tests/support/child_process.h"

namespace sprung::testing {
namespace {

// The environment wins; the build's own paths (compiled in) are the fallback, so a test binary
// run by hand from the build tree finds its binaries too.
absl::StatusOr<std::string> Env(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') value = fallback;
  if (value == nullptr || *value == '\0') {
    return absl::FailedPreconditionError(
        absl::StrCat(name, " is not set; run the test through ctest or set it by hand"));
  }
  return std::string(value);
}

}  // namespace

absl::StatusOr<std::string> BuildDir() { return Env("SPRUNG_BUILD_DIR", SPRUNG_DEFAULT_BUILD_DIR); }
absl::StatusOr<std::string> SourceDir() {
  return Env("SPRUNG_SOURCE_DIR", SPRUNG_DEFAULT_SOURCE_DIR);
}

absl::StatusOr<std::string> BuiltBinary(const std::string& relative) {
  SPRUNG_ASSIGN_OR_RETURN(std::string dir, BuildDir());
  std::string path = absl::StrCat(dir, "/", relative);
  if (access(path.c_str(), X_OK) != 0) {
    return absl::NotFoundError(absl::StrCat(path, ": not built (or not executable)"));
  }
  return path;
}

absl::StatusOr<std::string> WorkerBinary() { return BuiltBinary("worker/sprung-worker"); }
absl::StatusOr<std::string> CliBinary() { return BuiltBinary("cli/sprung"); }

absl::StatusOr<std::string> VersionOutput(const std::string& relative) {
  SPRUNG_ASSIGN_OR_RETURN(std::string path, BuiltBinary(relative));
  ChildProcessOptions options;
  options.binary = path;
  options.args = {"--version"};
  SPRUNG_ASSIGN_OR_RETURN(CommandResult r, RunCommand(options, absl::Seconds(30)));
  if (!r.exit.success()) {
    return absl::InternalError(
        absl::StrCat(relative, " --version: ", r.exit.ToString(), " ", r.stderr_text));
  }
  return r.stdout_text;
}

}  // namespace sprung::testing
