// A child process for multi-process tests: started with fork/exec, stdout and stderr captured
// to files (kept for post-mortem), waited on with timeouts, signalled, and always reaped.
//
//   auto worker = ChildProcess::Start({.binary = path, .args = {"--listen", "127.0.0.1:0"}});
//   auto groups = (*worker)->WaitForLine(R"(listening on (\S+))", absl::Seconds(30));
//   ...
//   (*worker)->Signal(SIGTERM);
//   auto exit = (*worker)->Wait(absl::Seconds(10));   // exit->exited && exit->code == 0
//
// The destructor SIGKILLs a child still running and reaps it, so a failing test leaves no
// process behind; the child also gets SIGKILL if the thread that started it dies
// (PR_SET_PDEATHSIG), so start children from the test's main thread.
// Not thread-safe: one thread drives one ChildProcess.
#ifndef SPRUNG_TESTS_SUPPORT_CHILD_PROCESS_H_
#define SPRUNG_TESTS_SUPPORT_CHILD_PROCESS_H_

#include <sys/types.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace sprung::testing {

struct ChildProcessOptions {
  std::string binary;                      // path of the executable
  std::vector<std::string> args;           // argv[1...]
  std::map<std::string, std::string> env;  // set on top of this process's environment
  std::vector<std::string> unset_env;      // removed from the inherited environment
  // Where <name>-<pid>-<n>.stdout/.stderr go; default $SPRUNG_BUILD_DIR/test-logs, else
  // $TMPDIR or /tmp.
  std::string log_dir;
  std::string name;  // file stem; default the binary's base name
};

struct ExitStatus {
  bool exited = false;  // exited normally (then `code` is valid), else killed by `signal`
  int code = 0;
  int signal = 0;
  bool success() const { return exited && code == 0; }
  std::string ToString() const;  // "exit code 3", "killed by signal 9 (Killed)"
};

class ChildProcess {
 public:
  // INVALID_ARGUMENT for an empty binary; NOT_FOUND / FAILED_PRECONDITION naming the path when
  // it cannot be executed (exec failures are reported here, not as a child exit code).
  static absl::StatusOr<std::unique_ptr<ChildProcess>> Start(const ChildProcessOptions& options);
  ~ChildProcess();

  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& stdout_path() const { return stdout_path_; }
  const std::string& stderr_path() const { return stderr_path_; }
  std::string ReadStdout() const;
  std::string ReadStderr() const;

  // Waits until a complete line of stdout matches `pattern` (std::regex ECMAScript, searched
  // anywhere in the line) and returns the match groups ([0] is the whole match).
  // DEADLINE_EXCEEDED after `timeout`, FAILED_PRECONDITION if the child exits first; both
  // messages include the end of the child's stderr.
  absl::StatusOr<std::vector<std::string>> WaitForLine(const std::string& pattern,
                                                       absl::Duration timeout);

  // FAILED_PRECONDITION if the child has already been reaped.
  absl::Status Signal(int signal);

  // Waits for the child to end. DEADLINE_EXCEEDED if it is still running after `timeout`
  // (it keeps running). Once reaped, returns the same status again.
  absl::StatusOr<ExitStatus> Wait(absl::Duration timeout);

  // SIGTERM, then SIGKILL if it has not ended after `grace`; returns how it ended.
  absl::StatusOr<ExitStatus> Stop(absl::Duration grace);

  // True while the child has not ended (reaps it if it has).
  bool IsRunning();

  // The last `max_bytes` of stderr, for failure messages.
  std::string StderrTail(std::size_t max_bytes = 2000) const;

 private:
  ChildProcess(pid_t pid, std::string stdout_path, std::string stderr_path)
      : pid_(pid), stdout_path_(std::move(stdout_path)), stderr_path_(std::move(stderr_path)) {}
  bool Reap(bool block);

  pid_t pid_;
  std::string stdout_path_;
  std::string stderr_path_;
  std::optional<ExitStatus> exit_;
};

// Runs a command to completion and returns its exit status and output. DEADLINE_EXCEEDED
// (after killing it) when it runs longer than `timeout`.
struct CommandResult {
  ExitStatus exit;
  std::string stdout_text;
  std::string stderr_text;
};
absl::StatusOr<CommandResult> RunCommand(const ChildProcessOptions& options,
                                         absl::Duration timeout);

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_CHILD_PROCESS_H_
