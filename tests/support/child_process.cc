#include "tests/support/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "tests/support/binaries.h"

extern char** environ;

namespace sprung::testing {
namespace {

std::string DefaultLogDir() {
  if (absl::StatusOr<std::string> build = BuildDir(); build.ok()) return *build + "/test-logs";
  if (const char* tmp = std::getenv("TMPDIR"); tmp != nullptr && *tmp) return tmp;
  return "/tmp";
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// NAME=VALUE strings of this process's environment with `options` applied.
std::vector<std::string> ChildEnvironment(const ChildProcessOptions& options) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const char* eq = std::strchr(*e, '=');
    if (eq != nullptr) env[std::string(*e, static_cast<std::size_t>(eq - *e))] = eq + 1;
  }
  for (const std::string& name : options.unset_env) env.erase(name);
  for (const auto& [name, value] : options.env) env[name] = value;
  std::vector<std::string> out;
  for (const auto& [name, value] : env) out.push_back(name + "=" + value);
  return out;
}

void SleepBriefly() { usleep(10 * 1000); }

}  // namespace

std::string ExitStatus::ToString() const {
  if (exited) return absl::StrCat("exit code ", code);
  return absl::StrCat("killed by signal ", signal, " (", strsignal(signal), ")");
}

absl::StatusOr<std::unique_ptr<ChildProcess>> ChildProcess::Start(
    const ChildProcessOptions& options) {
  if (options.binary.empty()) return absl::InvalidArgumentError("binary: empty path");
  if (access(options.binary.c_str(), X_OK) != 0) {
    return absl::NotFoundError(
        absl::StrCat(options.binary, ": not executable: ", std::strerror(errno)));
  }
  const std::string dir = options.log_dir.empty() ? DefaultLogDir() : options.log_dir;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  static std::atomic<int> counter{0};
  const std::string stem =
      absl::StrCat(dir, "/",
                   options.name.empty() ? std::filesystem::path(options.binary).filename().string()
                                        : options.name,
                   "-", getpid(), "-", counter.fetch_add(1));
  const std::string out_path = stem + ".stdout", err_path = stem + ".stderr";

  // Everything the child needs is built before fork: between fork and exec only
  // async-signal-safe calls are allowed (the parent has gRPC and gtest threads).
  std::vector<std::string> args = {options.binary};
  args.insert(args.end(), options.args.begin(), options.args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = ChildEnvironment(options);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  int exec_pipe[2] = {-1, -1};
  if (out_fd < 0 || err_fd < 0 || null_fd < 0 || pipe2(exec_pipe, O_CLOEXEC) != 0) {
    const std::string reason = std::strerror(errno);
    for (int fd : {out_fd, err_fd, null_fd, exec_pipe[0], exec_pipe[1]}) {
      if (fd >= 0) close(fd);
    }
    return absl::FailedPreconditionError(absl::StrCat(stem, ": cannot create logs: ", reason));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const std::string reason = std::strerror(errno);
    for (int fd : {out_fd, err_fd, null_fd, exec_pipe[0], exec_pipe[1]}) close(fd);
    return absl::ResourceExhaustedError(absl::StrCat("fork: ", reason));
  }
  if (pid == 0) {
    // Child. A test that crashes must not leave a worker listening forever.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    // Signal state is inherited across exec: undo whatever the test process set up.
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_UNBLOCK, &all, nullptr);
    signal(SIGPIPE, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGINT, SIG_DFL);
    dup2(null_fd, STDIN_FILENO);
    dup2(out_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    execve(argv[0], argv.data(), envp.data());
    const int exec_errno = errno;
    (void)!write(exec_pipe[1], &exec_errno, sizeof(exec_errno));
    _exit(127);
  }
  close(out_fd);
  close(err_fd);
  close(null_fd);
  close(exec_pipe[1]);
  int exec_errno = 0;
  ssize_t n;
  do {
    n = read(exec_pipe[0], &exec_errno, sizeof(exec_errno));
  } while (n < 0 && errno == EINTR);
  close(exec_pipe[0]);
  if (n > 0) {  // exec failed; the pipe closed on success without data
    waitpid(pid, nullptr, 0);
    return absl::FailedPreconditionError(
        absl::StrCat(options.binary, ": exec failed: ", std::strerror(exec_errno)));
  }
  return std::unique_ptr<ChildProcess>(new ChildProcess(pid, out_path, err_path));
}

ChildProcess::~ChildProcess() {
  if (!exit_.has_value()) {
    kill(pid_, SIGKILL);
    Reap(/*block=*/true);
  }
}

std::string ChildProcess::ReadStdout() const { return ReadWholeFile(stdout_path_); }
std::string ChildProcess::ReadStderr() const { return ReadWholeFile(stderr_path_); }

std::string ChildProcess::StderrTail(std::size_t max_bytes) const {
  std::string text = ReadStderr();
  if (text.size() > max_bytes) text = "..." + text.substr(text.size() - max_bytes);
  return text;
}

bool ChildProcess::Reap(bool block) {
  if (exit_.has_value()) return true;
  int status = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &status, block ? 0 : WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r != pid_) return false;
  ExitStatus exit;
  if (WIFEXITED(status)) {
    exit.exited = true;
    exit.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    exit.signal = WTERMSIG(status);
  }
  exit_ = exit;
  return true;
}

bool ChildProcess::IsRunning() { return !Reap(/*block=*/false); }

absl::Status ChildProcess::Signal(int signal) {
  if (exit_.has_value()) {
    return absl::FailedPreconditionError(
        absl::StrCat("pid ", pid_, " already ended: ", exit_->ToString()));
  }
  if (kill(pid_, signal) != 0) {
    return absl::InternalError(absl::StrCat("kill(", pid_, "): ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

absl::StatusOr<ExitStatus> ChildProcess::Wait(absl::Duration timeout) {
  const absl::Time deadline = absl::Now() + timeout;
  while (!Reap(/*block=*/false)) {
    if (absl::Now() >= deadline) {
      return absl::DeadlineExceededError(
          absl::StrCat("pid ", pid_, " still running after ", absl::FormatDuration(timeout)));
    }
    SleepBriefly();
  }
  return *exit_;
}

absl::StatusOr<ExitStatus> ChildProcess::Stop(absl::Duration grace) {
  if (exit_.has_value()) return *exit_;
  kill(pid_, SIGTERM);
  absl::StatusOr<ExitStatus> exit = Wait(grace);
  if (exit.ok()) return exit;
  kill(pid_, SIGKILL);
  Reap(/*block=*/true);
  return *exit_;
}

absl::StatusOr<std::vector<std::string>> ChildProcess::WaitForLine(const std::string& pattern,
                                                                   absl::Duration timeout) {
  const std::regex re(pattern);
  const absl::Time deadline = absl::Now() + timeout;
  while (true) {
    // Check for exit before reading, so output written just before exiting is still seen.
    const bool ended = !IsRunning();
    std::istringstream text(ReadStdout());
    std::string line;
    while (std::getline(text, line)) {
      if (text.eof()) break;  // an unterminated last line may still be being written
      std::smatch match;
      if (std::regex_search(line, match, re)) {
        return std::vector<std::string>(match.begin(), match.end());
      }
    }
    if (ended) {
      return absl::FailedPreconditionError(absl::StrCat("pid ", pid_, " ended (", exit_->ToString(),
                                                        ") before printing a line matching /",
                                                        pattern, "/; stderr:\n", StderrTail()));
    }
    if (absl::Now() >= deadline) {
      return absl::DeadlineExceededError(
          absl::StrCat("pid ", pid_, " printed no line matching /", pattern, "/ within ",
                       absl::FormatDuration(timeout), "; stderr:\n", StderrTail()));
    }
    SleepBriefly();
  }
}

absl::StatusOr<CommandResult> RunCommand(const ChildProcessOptions& options,
                                         absl::Duration timeout) {
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<ChildProcess> child, ChildProcess::Start(options));
  absl::StatusOr<ExitStatus> exit = child->Wait(timeout);
  if (!exit.ok()) {
    child->Stop(absl::ZeroDuration()).IgnoreError();
    return absl::DeadlineExceededError(absl::StrCat(options.binary, " ran longer than ",
                                                    absl::FormatDuration(timeout), "; stderr:\n",
                                                    child->StderrTail()));
  }
  return CommandResult{*exit, child->ReadStdout(), child->ReadStderr()};
}

}  // namespace sprung::testing
