#include "bench/line_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace sprung::bench {

absl::StatusOr<std::unique_ptr<LineProcess>> LineProcess::Start(
    const std::vector<std::string>& argv) {
  if (argv.empty()) return absl::InvalidArgumentError("LineProcess: no program");
  // A child that died must make WriteLine fail with EPIPE, not kill the bench with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  int in[2];   // parent writes in[1], child reads in[0]
  int out[2];  // child writes out[1], parent reads out[0]
  if (pipe(in) != 0) return absl::InternalError(absl::StrCat("pipe: ", std::strerror(errno)));
  if (pipe(out) != 0) {
    close(in[0]);
    close(in[1]);
    return absl::InternalError(absl::StrCat("pipe: ", std::strerror(errno)));
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return absl::InternalError(absl::StrCat("fork: ", std::strerror(errno)));
  if (pid == 0) {
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    close(in[0]);
    close(in[1]);
    close(out[0]);
    close(out[1]);
    execv(args[0], args.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  return std::unique_ptr<LineProcess>(
      new LineProcess(pid, fdopen(in[1], "w"), fdopen(out[0], "r")));
}

LineProcess::~LineProcess() {
  fclose(to_child_);  // the child sees end of input and ends
  fclose(from_child_);
  int status = 0;
  waitpid(pid_, &status, 0);
}

absl::StatusOr<std::string> LineProcess::ReadLine() {
  std::string line;
  int c;
  while ((c = fgetc(from_child_)) != EOF && c != '\n') line.push_back(static_cast<char>(c));
  if (c == EOF && line.empty()) return absl::OutOfRangeError("the child closed its output");
  return line;
}

absl::Status LineProcess::WriteLine(const std::string& line) {
  if (fputs(line.c_str(), to_child_) < 0 || fputc('\n', to_child_) == EOF ||
      fflush(to_child_) != 0) {
    return absl::InternalError(absl::StrCat("writing to the child: ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

}  // namespace sprung::bench
