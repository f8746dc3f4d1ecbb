// Shared pieces of the bench suite (bench/suite_main.cc): timing, medians, least-squares fits,
// Markdown output and the requests every section evaluates. Not part of the product.
#ifndef SPRUNG_BENCH_BENCH_UTIL_H_
#define SPRUNG_BENCH_BENCH_UTIL_H_

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"
#include "sprung/v1/simulator.pb.h"
#include "tests/support/worker_process.h"

namespace sprung::bench {

struct SuiteOptions {
  bool quick = false;  // smoke run: fewer repetitions, smaller problems
  int repetitions = 5;  // runs per figure; the median is reported
  std::string build_dir;
  std::string models;  // accuracy section: only the cases whose label contains this
};

// Seconds of wall time that fn() takes.
double TimeSeconds(const std::function<void()>& fn);
// Seconds of this thread's CPU time that fn() takes: single-threaded figures use it, since on
// a shared machine wall time also counts the time other processes held the core.
double CpuSeconds(const std::function<void()>& fn);

double Median(std::vector<double> values);
double Mean(const std::vector<double>& values);
double StdDev(const std::vector<double>& values);  // sample standard deviation

// y = intercept + slope x by least squares, with the coefficient of determination.
struct LinearFit {
  double slope = 0.0;
  double intercept = 0.0;
  double r2 = 0.0;
};
LinearFit FitLine(const std::vector<double>& x, const std::vector<double>& y);

// Markdown table: header then rows, each cell already formatted.
void PrintTable(const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows);
std::string Fixed(double value, int decimals);

// A road load case for `topology`: ISO 8608 class C road at 20 m/s on every channel that takes
// the common excitation, `duration` s with outputs at `rate` Hz, the RMS of `output` (empty:
// the model's first output) as the one metric, and `candidates` candidates overriding nothing
// (catalogue defaults) unless `vary` names two parameters that each candidate shifts a little.
v1::EvaluateRequest RoadRequest(const std::string& topology, double duration, double rate,
                                int candidates, const std::string& output = "",
                                const std::vector<std::string>& vary = {});

// Runs a shell command and parses what it prints as JSON (the Python comparisons print one
// document). INTERNAL when it cannot run, exits non-zero or prints something else.
absl::StatusOr<nlohmann::json> RunJsonCommand(const std::string& command);

// `count` sprung-worker processes on loopback at their default options, and their addresses;
// the workers stop when the value is destroyed.
struct LocalWorkers {
  std::vector<std::unique_ptr<testing::WorkerProcess>> processes;
  std::vector<std::string> addresses;
};
absl::StatusOr<LocalWorkers> StartLocalWorkers(int count);

// One line a human reads while the suite runs (stderr, so stdout stays Markdown).
void Progress(const std::string& line);

}  // namespace sprung::bench

#endif  // SPRUNG_BENCH_BENCH_UTIL_H_
