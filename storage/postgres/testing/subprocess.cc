#include "storage/postgres/testing/subprocess.h"

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"

namespace sprung::pgtest {

absl::StatusOr<RunAs> PostgresIdentity() {
  if (geteuid() != 0) return RunAs{};
  struct passwd* pw = getpwnam("postgres");
  if (pw == nullptr) {
    return absl::FailedPreconditionError(
        "running as root, and PostgreSQL refuses to run as root, but there is no `postgres` "
        "user to run it as (install Debian's postgresql package)");
  }
  return RunAs{pw->pw_uid, pw->pw_gid};
}

absl::StatusOr<pid_t> Spawn(const std::vector<std::string>& argv, const std::string& log_path,
                            const std::string& cwd, const RunAs& who) {
  // Everything the child needs is prepared before fork(): after it only async-signal-safe calls
  // are allowed, because other threads may hold locks (malloc's included).
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  int log_fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0)
    return absl::InternalError(absl::StrCat("open ", log_path, ": ", strerror(errno)));
  if (who.uid.has_value() && fchown(log_fd, *who.uid, *who.gid) != 0) {
    close(log_fd);
    return absl::InternalError(absl::StrCat("chown ", log_path, ": ", strerror(errno)));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log_fd);
    return absl::InternalError(absl::StrCat("fork: ", strerror(errno)));
  }
  if (pid == 0) {
    setpgid(0, 0);
    int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    if (who.uid.has_value()) {
      if (setgroups(0, nullptr) != 0 || setgid(*who.gid) != 0 || setuid(*who.uid) != 0) _exit(126);
    }
    // After setuid: changing credentials clears the parent-death signal.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(125);  // the parent died before prctl took effect
    if (chdir(cwd.c_str()) != 0) _exit(124);
    execv(args[0], args.data());
    _exit(127);
  }
  close(log_fd);
  return pid;
}

std::optional<int> WaitFor(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0) return -1;  // not our child any more (already reaped)
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

absl::Status RunToCompletion(const std::vector<std::string>& argv, const std::string& log_path,
                             const std::string& cwd, const RunAs& who,
                             std::chrono::milliseconds timeout) {
  SPRUNG_ASSIGN_OR_RETURN(pid_t pid, Spawn(argv, log_path, cwd, who));
  std::optional<int> status = WaitFor(pid, timeout);
  if (!status.has_value()) {
    kill(-pid, SIGKILL);
    WaitFor(pid, std::chrono::seconds(5));
    return absl::DeadlineExceededError(
        absl::StrCat(absl::StrJoin(argv, " "), " did not finish; log:\n", FileTail(log_path)));
  }
  if (!WIFEXITED(*status) || WEXITSTATUS(*status) != 0) {
    return absl::InternalError(absl::StrCat(absl::StrJoin(argv, " "), " failed (wait status ",
                                            *status, "); log:\n", FileTail(log_path)));
  }
  return absl::OkStatus();
}

std::string FileTail(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.size() > max_bytes) text = "..." + text.substr(text.size() - max_bytes);
  return text;
}

}  // namespace sprung::pgtest
