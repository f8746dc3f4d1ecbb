// sprung iterate: reconstruct a model's input channels from measured responses by virtual
// iteration (coordinator/identification/virtual_iteration.h), in this process. The spec is a
// sprung.v1.VirtualIterationSpec in YAML or JSON; --csv writes the reconstructed inputs.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "absl/strings/str_format.h"
#include "absl/strings/str_cat.h"
#include "cli/client/proto_file.h"
#include "cli/progress.h"
#include "cli/verbs.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/io/virtual_iteration_spec.h"
#include "coordinator/identification/virtual_iteration.h"
#include "nlohmann/json.hpp"
#include "sprung/v1/identification.pb.h"

namespace sprung::cli {
namespace {

namespace id = coordinator::identification;
constexpr const char* kVerb = "iterate";

struct IterateFlags {
  std::string spec;
  std::string csv;
  bool json = false;
  bool quiet = false;
  int threads = 0;
};

void PrintText(const id::VirtualIterationProblem& p, const id::VirtualIterationResult& r) {
  std::cout << absl::StrFormat("%-9s %10s", "iteration", "error");
  for (const std::string& o : p.outputs) std::cout << absl::StrFormat(" %14s", o);
  std::cout << "\n";
  for (const id::VirtualIterationStep& s : r.steps) {
    std::cout << absl::StrFormat("%-9d %10.5f", s.iteration, s.error);
    for (double e : s.output_errors) std::cout << absl::StrFormat(" %14.5f", e);
    std::cout << "\n";
  }
  std::cout << absl::StrFormat("\nerror %.5f -> %.5f over %d iterations (errors are RMS(target - "
                               "response) / RMS(target))\n",
                               r.steps.front().error, r.steps.back().error,
                               r.steps.back().iteration);
}

nlohmann::json ResultJson(const id::VirtualIterationSetup& setup,
                          const id::VirtualIterationResult& r) {
  nlohmann::json steps = nlohmann::json::array();
  for (const id::VirtualIterationStep& s : r.steps) {
    nlohmann::json outputs = nlohmann::json::object();
    for (std::size_t o = 0; o < s.output_errors.size(); ++o) {
      outputs[setup.problem.outputs[o]] = s.output_errors[o];
    }
    steps.push_back({{"iteration", s.iteration}, {"error", s.error}, {"output_errors", outputs}});
  }
  return {{"name", setup.name},
          {"steps", steps},
          {"inputs", setup.problem.inputs},
          {"sample_rate", setup.problem.sample_rate},
          {"samples", r.inputs.empty() ? 0 : r.inputs[0].size()}};
}

// time, then one column per reconstructed channel, on the record's time base.
absl::Status WriteCsv(const std::string& path, const id::VirtualIterationSetup& setup,
                      const id::VirtualIterationResult& r) {
  std::ofstream out(path, std::ios::binary);
  out << "time";
  for (const std::string& c : setup.problem.inputs) out << "," << c;
  out << "\n";
  const std::size_t n = r.inputs[0].size();
  for (std::size_t k = 0; k < n; ++k) {
    out << absl::StrFormat("%.9g", setup.t_start + static_cast<double>(k) / setup.problem.sample_rate);
    for (const std::vector<double>& channel : r.inputs) out << absl::StrFormat(",%.9g", channel[k]);
    out << "\n";
  }
  out.close();
  if (!out) return absl::PermissionDeniedError("--csv: cannot write " + path);
  return absl::OkStatus();
}

int RunIterate(const IterateFlags& flags) {
  v1::VirtualIterationSpec spec;
  if (absl::Status s = ReadMessageFile(flags.spec, &spec); !s.ok()) {
    return Fail(kVerb, s, kExitUsage);
  }
  const std::size_t slash = flags.spec.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : flags.spec.substr(0, slash);
  absl::StatusOr<id::VirtualIterationSetup> setup = id::VirtualIterationFromSpec(spec, dir);
  if (!setup.ok()) return Fail(kVerb, setup.status(), kExitUsage);
  const int threads = flags.threads > 0
                          ? flags.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  coordinator::InProcessEvaluator evaluator(threads);
  // One run per iteration after the zero-input run (iteration 0).
  Progress progress(kVerb, Progress::ModeFor(flags.quiet, flags.json), &std::cerr);
  const int runs = setup->problem.iterations + 1;
  id::VirtualIterationObserver on_step = [&](const id::VirtualIterationStep& s) {
    progress.Update(absl::StrCat("iteration ", s.iteration), s.iteration + 1, runs, "runs");
    progress.Note(absl::StrFormat("iteration %d: error %.5f", s.iteration, s.error));
  };
  absl::StatusOr<id::VirtualIterationResult> result =
      id::VirtualIteration(setup->problem, evaluator, {}, on_step);
  progress.Finish();
  if (!result.ok()) {
    return Fail(kVerb, result.status(),
                absl::IsInvalidArgument(result.status()) ? kExitUsage : kExitFailure);
  }
  if (!flags.csv.empty()) {
    if (absl::Status s = WriteCsv(flags.csv, *setup, *result); !s.ok()) {
      return Fail(kVerb, s, kExitFailure);
    }
  }
  if (flags.json) {
    std::cout << ResultJson(*setup, *result).dump(2) << "\n";
  } else {
    PrintText(setup->problem, *result);
  }
  return kExitOk;
}

}  // namespace

Verb AddIterateVerb(CLI::App& app) {
  auto flags = std::make_shared<IterateFlags>();
  CLI::App* command = app.add_subcommand(
      "iterate", "reconstruct a model's input channels from measured responses (virtual iteration)");
  command->add_option("spec", flags->spec, "VirtualIterationSpec (YAML or JSON)")->required();
  command->add_flag("--json", flags->json, "print the iteration errors as JSON");
  command->add_option("--csv", flags->csv, "write time and the reconstructed inputs here");
  command->add_option("--threads", flags->threads, "simulation threads (default: all cores)");
  command->add_flag("--quiet", flags->quiet, "no progress on stderr");
  return {command, [flags] { return RunIterate(*flags); }};
}

}  // namespace sprung::cli
