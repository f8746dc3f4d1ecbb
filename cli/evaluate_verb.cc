// sprung evaluate: the same request as `simulate`, sent to a sprung-worker. The worker's own
// catalogue decides the default metrics, so the CLI and the worker may be different builds.
#include <memory>

#include "absl/time/time.h"
#include "cli/evaluation_output.h"
#include "cli/request_flags.h"
#include "cli/verbs.h"
#include "cli/worker_client.h"
#include "worker/service/convert.h"

namespace sprung::cli {
namespace {

struct EvaluateFlags {
  RequestFlags request;
  std::string worker;
  double deadline_s = 60.0;
};

int RunEvaluate(const EvaluateFlags& flags) {
  if (flags.worker.empty()) {
    return Fail("evaluate", absl::InvalidArgumentError("--worker: required (or set SPRUNG_WORKER)"),
                kExitUsage);
  }
  WorkerClient client(flags.worker);
  const absl::Duration deadline = absl::Seconds(flags.deadline_s);
  absl::StatusOr<v1::ListModelsResponse> catalogue = client.ListModels(deadline);
  if (!catalogue.ok()) return Fail("evaluate", catalogue.status(), kExitFailure);
  absl::StatusOr<v1::EvaluateRequest> request =
      BuildRequest(flags.request, worker::ToSim(*catalogue));
  if (!request.ok()) {
    return Fail("evaluate", request.status(), ExitCodeForBuildError(request.status()));
  }
  absl::StatusOr<v1::EvaluateResponse> response = client.Evaluate(*request, deadline);
  if (!response.ok()) return Fail("evaluate", response.status(), kExitFailure);
  return ReportEvaluations("evaluate", flags.request, *request, *response);
}

}  // namespace

Verb AddEvaluateVerb(CLI::App& app) {
  auto flags = std::make_shared<EvaluateFlags>();
  flags->worker = EnvOr("SPRUNG_WORKER", "");
  CLI::App* command = app.add_subcommand("evaluate", "evaluate a model on a sprung-worker");
  command->add_option("--worker", flags->worker, "HOST:PORT of the worker (env SPRUNG_WORKER)");
  command->add_option("--deadline", flags->deadline_s, "seconds per call (default 60)")
      ->check(CLI::PositiveNumber);
  AddRequestFlags(command, &flags->request);
  return {command, [flags] { return RunEvaluate(*flags); }};
}

}  // namespace sprung::cli
