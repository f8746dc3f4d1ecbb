// sprung simulate: builds one EvaluateRequest from flags or a file and evaluates it in this
// process through worker/sim (no server), with the code path the worker itself uses.
#include <memory>

#include "cli/evaluation_output.h"
#include "cli/request_flags.h"
#include "cli/verbs.h"
#include "worker/sim/catalogue.h"

namespace sprung::cli {
namespace {

int RunSimulate(const RequestFlags& flags) {
  absl::StatusOr<v1::EvaluateRequest> request = BuildRequest(flags, sim::GetCatalogue());
  if (!request.ok()) {
    return Fail("simulate", request.status(), ExitCodeForBuildError(request.status()));
  }
  absl::StatusOr<v1::EvaluateResponse> response = EvaluateHere("simulate", flags, *request);
  if (!response.ok()) return Fail("simulate", response.status(), kExitFailure);
  return ReportEvaluations("simulate", flags, *request, *response);
}

}  // namespace

Verb AddSimulateVerb(CLI::App& app) {
  auto flags = std::make_shared<RequestFlags>();
  CLI::App* command = app.add_subcommand("simulate", "evaluate a model in this process");
  AddRequestFlags(command, flags.get());
  command->add_flag("--quiet", flags->quiet, "no progress on stderr");
  return {command, [flags] { return RunSimulate(*flags); }};
}

}  // namespace sprung::cli
