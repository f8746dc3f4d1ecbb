// Minimal fork/exec helpers for LocalPostgres: run a PostgreSQL binary, optionally as another
// user (PostgreSQL refuses to run as root), with its output appended to a log file.
// Not a general process library: just what starting a throw-away server needs.
#ifndef SPRUNG_STORAGE_POSTGRES_TESTING_SUBPROCESS_H_
#define SPRUNG_STORAGE_POSTGRES_TESTING_SUBPROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::pgtest {

// Who a child runs as. An empty RunAs (the default) keeps the caller's identity.
struct RunAs {
  std::optional<uid_t> uid;
  std::optional<gid_t> gid;
};

// The `postgres` system user when the caller is root (Debian's postgresql package creates it),
// the caller itself otherwise. FAILED_PRECONDITION when root and there is no such user.
absl::StatusOr<RunAs> PostgresIdentity();

// Starts argv[0] (an absolute path) with argv, stdout and stderr appended to `log_path`, in its
// own process group, as `who`, working directory `cwd`. The child gets SIGKILL if the thread
// that started it exits, so a crashed test leaves no server behind.
absl::StatusOr<pid_t> Spawn(const std::vector<std::string>& argv, const std::string& log_path,
                            const std::string& cwd, const RunAs& who);

// Waits up to `timeout` for `pid` to exit; returns its wait status, or nullopt on time-out.
std::optional<int> WaitFor(pid_t pid, std::chrono::milliseconds timeout);

// Spawns and waits; INTERNAL with the end of the log when the command fails.
absl::Status RunToCompletion(const std::vector<std::string>& argv, const std::string& log_path,
                             const std::string& cwd, const RunAs& who,
                             std::chrono::milliseconds timeout);

// The last `max_bytes` of a file, for error messages.
std::string FileTail(const std::string& path, std::size_t max_bytes = 2000);

}  // namespace sprung::pgtest

#endif  // SPRUNG_STORAGE_POSTGRES_TESTING_SUBPROCESS_H_
