// A child process spoken to a line at a time over its stdin and stdout (its stderr is
// inherited), for benchmarks that drive another tool's optimiser step by step.
//
//   auto child = LineProcess::Start({"/usr/bin/python3", "script.py", "1"});
//   SPRUNG_ASSIGN_OR_RETURN(std::string line, (*child)->ReadLine());
//   SPRUNG_RETURN_IF_ERROR((*child)->WriteLine("ok 1.5 0"));
//
// The destructor closes the pipes and waits for the child. Start ignores SIGPIPE in this
// process, so writing to a child that died is an error, not the end of the bench. Not
// thread-safe.
#ifndef SPRUNG_BENCH_LINE_PROCESS_H_
#define SPRUNG_BENCH_LINE_PROCESS_H_

#include <sys/types.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace sprung::bench {

class LineProcess {
 public:
  // argv[0] is the executable's path.
  static absl::StatusOr<std::unique_ptr<LineProcess>> Start(const std::vector<std::string>& argv);
  ~LineProcess();
  LineProcess(const LineProcess&) = delete;
  LineProcess& operator=(const LineProcess&) = delete;

  // The next line without its newline; OUT_OF_RANGE once the child closed its stdout.
  absl::StatusOr<std::string> ReadLine();
  absl::Status WriteLine(const std::string& line);

 private:
  LineProcess(pid_t pid, FILE* to_child, FILE* from_child)
      : pid_(pid), to_child_(to_child), from_child_(from_child) {}
  pid_t pid_;
  FILE* to_child_;
  FILE* from_child_;
};

}  // namespace sprung::bench

#endif  // SPRUNG_BENCH_LINE_PROCESS_H_
