// sprung identify: fit a model to measured records, trace the residual to missing effects and
// add them until none is accepted (coordinator/identification), in this process. The spec is a
// sprung.v1.IdentificationSpec in YAML or JSON; --report writes a self-contained HTML report.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "cli/client/proto_file.h"
#include "cli/verbs.h"
#include "coordinator/dispatch/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/report_html.h"
#include "coordinator/identification/result_json.h"
#include "coordinator/identification/spec_proto.h"
#include "sprung/v1/identification.pb.h"

namespace sprung::cli {
namespace {

namespace id = coordinator::identification;
constexpr const char* kVerb = "identify";

struct IdentifyFlags {
  std::string spec;
  std::string report;
  bool json = false;
  bool quiet = false;
  int threads = 0;
};

void PrintText(const id::IdentificationResult& r) {
  std::cout << absl::StrFormat("%-4s %-22s %10s %10s %12s %10s %4s\n", "step", "effect",
                               "fit_err", "valid_err", "bic", "delta_bic", "k");
  for (const id::Step& s : r.steps) {
    std::cout << absl::StrFormat("%-4d %-22s %10.5f %10.5f %12.1f %10.1f %4d\n", s.index,
                                 s.effect.empty() ? "(nominal)" : s.effect, s.fit.fit_error,
                                 s.fit.validation_error, s.fit.bic, s.delta_bic, s.fit.k);
  }
  const id::Step& last = r.steps.back();
  std::cout << "\nparameters (final):\n";
  for (const id::ParameterEstimate& p : last.fit.parameters) {
    std::cout << absl::StrFormat("  %-30s %14.6g +- %-10.3g\n", p.name, p.value, p.std_error);
  }
  for (const std::string& w : last.fit.warnings) std::cout << "  warning: " << w << "\n";
  std::cout << absl::StrFormat("\nvalidation error %.5f -> %.5f; effects: %s\n",
                               r.initial_validation_error, r.final_validation_error,
                               r.effects.empty() ? "none" : absl::StrJoin(r.effects, ", "));
}

int RunIdentify(const IdentifyFlags& flags) {
  v1::IdentificationSpec spec;
  if (absl::Status s = ReadMessageFile(flags.spec, &spec); !s.ok()) {
    return Fail(kVerb, s, kExitUsage);
  }
  const std::size_t slash = flags.spec.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : flags.spec.substr(0, slash);
  absl::StatusOr<id::IdentificationProblem> problem = id::ProblemFromSpec(spec, dir);
  if (!problem.ok()) return Fail(kVerb, problem.status(), kExitUsage);
  if (absl::Status s = id::ValidateProblem(*problem); !s.ok()) return Fail(kVerb, s, kExitUsage);
  const int threads = flags.threads > 0
                          ? flags.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  coordinator::InProcessEvaluator evaluator(threads);
  id::RunControl control;
  if (!flags.quiet) {
    control.on_step = [](const id::Step& s) {
      std::cerr << absl::StrFormat("sprung identify: step %d %s: fit %.5f, validation %.5f\n",
                                   s.index, s.effect.empty() ? "(nominal)" : s.effect,
                                   s.fit.fit_error, s.fit.validation_error);
    };
  }
  absl::StatusOr<id::IdentificationResult> result = id::Identify(*problem, evaluator, control);
  if (!result.ok()) {
    return Fail(kVerb, result.status(),
                absl::IsInvalidArgument(result.status()) ? kExitUsage : kExitFailure);
  }
  if (!flags.report.empty()) {
    std::string label = problem->outputs[0].target;
    std::ofstream out(flags.report, std::ios::binary);
    out << id::ReportHtml(*result, label,
                          absl::StrCat("Spec ", flags.spec, "; model ", problem->model.topology,
                                       "; errors are normalised (docs/identification.md)."));
    if (!out) {
      return Fail(kVerb, absl::PermissionDeniedError("--report: cannot write " + flags.report),
                  kExitFailure);
    }
  }
  if (flags.json) {
    std::cout << id::ResultToJson(*result).dump(2) << "\n";
  } else {
    PrintText(*result);
  }
  return kExitOk;
}

}  // namespace

Verb AddIdentifyVerb(CLI::App& app) {
  auto flags = std::make_shared<IdentifyFlags>();
  CLI::App* command = app.add_subcommand(
      "identify", "identify model parameters and missing effects from measured records, offline");
  command->add_option("spec", flags->spec, "IdentificationSpec (YAML or JSON)")->required();
  command->add_flag("--json", flags->json, "print the result as JSON");
  command->add_option("--report", flags->report, "write a self-contained HTML report here");
  command->add_option("--threads", flags->threads, "simulation threads (default: all cores)");
  command->add_flag("--quiet", flags->quiet, "no progress lines on stderr");
  return {command, [flags] { return RunIdentify(*flags); }};
}

}  // namespace sprung::cli
