// sprung identify: fit a model to measured records, trace the residual to missing effects and
// add them until none is accepted (coordinator/identification). By default in this process;
// with --coordinator as a study there (records sent inline), and with --study the stored
// result of one. The spec is a sprung.v1.IdentificationSpec in YAML or JSON; --report writes
// a self-contained HTML report. Every path prints the result the same way.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "cli/client/proto_file.h"
#include "cli/client/studies_client.h"
#include "cli/progress.h"
#include "cli/study_follow.h"
#include "cli/study_output.h"
#include "cli/verbs.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/report_html.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/io/spec_proto.h"
#include "sprung/v1/identification.pb.h"
#include "sprung/v1/studies.pb.h"
#include "proto/json/study_json.h"
#include "worker/service/convert.h"

namespace sprung::cli {
namespace {

namespace id = coordinator::identification;
constexpr const char* kVerb = "identify";
constexpr char kResultKind[] = "identification";

struct IdentifyFlags {
  std::string spec;
  std::string report;
  bool json = false;
  bool quiet = false;
  int threads = 0;
  std::string coordinator;  // empty: offline (or $SPRUNG_COORDINATOR with --study)
  std::string study;
  bool detach = false;
};

// "(nominal)", the effect added, or "-effect" for one backward elimination removed.
std::string StepLabel(const id::Step& s) {
  if (s.effect.empty()) return "(nominal)";
  return s.removed ? "-" + s.effect : s.effect;
}

void PrintText(const id::IdentificationResult& r) {
  std::cout << absl::StrFormat("%-4s %-22s %10s %10s %12s %10s %4s\n", "step", "effect",
                               "fit_err", "valid_err", "bic", "delta_bic", "k");
  for (const id::Step& s : r.steps) {
    std::cout << absl::StrFormat("%-4d %-22s %10.5f %10.5f %12.1f %10.1f %4d\n", s.index,
                                 StepLabel(s), s.fit.fit_error,
                                 s.fit.validation_error, s.fit.bic, s.delta_bic, s.fit.k);
  }
  if (!r.steps.empty()) {
    const id::Step& last = r.steps.back();
    std::cout << "\nparameters (final):\n";
    for (const id::ParameterEstimate& p : last.fit.parameters) {
      std::cout << absl::StrFormat("  %-30s %14.6g +- %-10.3g\n", p.name, p.value, p.std_error);
    }
    if (!last.fit.constraints.empty()) std::cout << "constraints (final):\n";
    for (const id::LimitCheck& c : last.fit.constraints) {
      std::cout << absl::StrFormat("  %-30s %14.6g %s %-10.6g %s\n", c.name, c.value,
                                   c.at_least ? ">=" : "<=", c.bound,
                                   c.violation > 0 ? "violated" : "kept");
    }
    for (const std::string& w : last.fit.warnings) std::cout << "  warning: " << w << "\n";
  }
  std::cout << absl::StrFormat("\nvalidation error %.5f -> %.5f; effects: %s\n",
                               r.initial_validation_error, r.final_validation_error,
                               r.effects.empty() ? "none" : absl::StrJoin(r.effects, ", "));
  if (!r.structure.summary.empty()) std::cout << "remaining: " << r.structure.summary << "\n";
}

// The result as every path prints it: --report's page, then JSON or the text table.
// `output_label` names the plotted output; `source` says where the result came from.
int PrintResult(const IdentifyFlags& flags, const id::IdentificationResult& result,
                const std::string& output_label, const std::string& source,
                const std::string& topology) {
  if (!flags.report.empty()) {
    std::ofstream out(flags.report, std::ios::binary);
    out << id::ReportHtml(result, output_label,
                          absl::StrCat(source, "; model ", topology,
                                       "; errors are normalised (docs/identification.md)."));
    if (!out) {
      return Fail(kVerb, absl::PermissionDeniedError("--report: cannot write " + flags.report),
                  kExitFailure);
    }
  }
  if (flags.json) {
    std::cout << id::ResultToJson(result).dump(2) << "\n";
  } else {
    PrintText(result);
  }
  return kExitOk;
}

std::string Directory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

// "dir/identify-qc.yaml" -> "identify-qc": the study's name when the spec has none.
std::string BaseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name;
}

int RunOffline(const IdentifyFlags& flags, const v1::IdentificationSpec& spec) {
  absl::StatusOr<id::IdentificationProblem> problem =
      id::ProblemFromSpec(spec, Directory(flags.spec));
  if (!problem.ok()) return Fail(kVerb, problem.status(), kExitUsage);
  if (absl::Status s = id::ValidateProblem(*problem); !s.ok()) return Fail(kVerb, s, kExitUsage);
  const int threads = flags.threads > 0
                          ? flags.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  coordinator::InProcessEvaluator evaluator(threads);
  // The loop stops when no effect is accepted, so its total is an upper bound.
  Progress progress(kVerb, Progress::ModeFor(flags.quiet, flags.json), &std::cerr,
                    /*upper_bound_total=*/true);
  const int64_t most = id::EstimatedEvaluations(*problem);
  int64_t done = 0;
  id::RunControl control;
  control.on_step = [&progress](const id::Step& s) {
    progress.Note(absl::StrFormat("step %d %s: fit %.5f, validation %.5f", s.index,
                                  StepLabel(s), s.fit.fit_error, s.fit.validation_error));
  };
  control.on_evaluated = [&](const id::EvaluatedBatch& batch) {
    done += static_cast<int64_t>(batch.responses->size());
    progress.Update(absl::StrCat("step ", batch.step, ": ", batch.phase), done, most);
    return absl::OkStatus();
  };
  absl::StatusOr<id::IdentificationResult> result = id::Identify(*problem, evaluator, control);
  progress.Finish();
  if (!result.ok()) {
    return Fail(kVerb, result.status(),
                absl::IsInvalidArgument(result.status()) ? kExitUsage : kExitFailure);
  }
  return PrintResult(flags, *result, problem->outputs[0].target,
                     absl::StrCat("Spec ", flags.spec), problem->model.topology);
}

// A finished identification study's stored result, printed as offline. Fails (exit 1) while
// it runs, when it failed or was cancelled, and when it stored no result. `spec_file` (empty
// when not known) goes into the report's note.
int PrintStudyResult(const IdentifyFlags& flags, StudiesClient& client,
                     const std::string& study_id, const std::string& spec_file) {
  absl::StatusOr<v1::Study> study = client.Get(study_id);
  if (!study.ok()) return Fail(kVerb, study.status(), kExitFailure);
  if (!study_json::IsTerminal(study->state())) {
    return Fail(kVerb,
                absl::FailedPreconditionError(absl::StrCat(
                    "study ", study_id, " is ", study_json::StateName(study->state()),
                    " (not finished; follow it with sprung watch ", study_id, ")")),
                kExitFailure);
  }
  if (study->state() != v1::COMPLETED) {
    return Fail(kVerb,
                absl::AbortedError(absl::StrCat("study ", study_id, " ended ",
                                                study_json::StateName(study->state()), ": ",
                                                study->message())),
                kExitFailure);
  }
  absl::StatusOr<v1::StudyResults> results = client.Results(study_id);
  if (!results.ok()) return Fail(kVerb, results.status(), kExitFailure);
  const v1::StoredAnalysis* stored = nullptr;
  std::vector<std::string> kinds;
  for (const v1::StoredAnalysis& a : results->analyses()) {
    kinds.push_back(a.kind());
    if (a.kind() == kResultKind) stored = &a;
  }
  if (stored == nullptr) {
    return Fail(kVerb,
                absl::NotFoundError(absl::StrCat(
                    "study ", study_id, " has no '", kResultKind, "' analysis (it has ",
                    kinds.empty() ? "none" : absl::StrJoin(kinds, ", "), ")")),
                kExitFailure);
  }
  const nlohmann::json j =
      nlohmann::json::parse(stored->json(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    return Fail(kVerb, absl::DataLossError("stored identification analysis: not JSON"),
                kExitFailure);
  }
  absl::StatusOr<id::IdentificationResult> result = id::ResultFromJson(j);
  if (!result.ok()) {
    return Fail(kVerb,
                absl::DataLossError(absl::StrCat("stored identification analysis: ",
                                                 result.status().message())),
                kExitFailure);
  }
  const v1::IdentificationSpec& spec = study->spec().algorithm().identification();
  const std::string label = spec.outputs_size() > 0 ? spec.outputs(0).target() : "output";
  const std::string source = spec_file.empty()
                                 ? absl::StrCat("Study ", study_id)
                                 : absl::StrCat("Spec ", spec_file, ", study ", study_id);
  return PrintResult(flags, *result, label, source, worker::ModelName(spec.model()));
}

// Submits the spec as a study with its records inline, after the checks the offline path
// makes (a bad spec fails here, exit 2, before anything is sent), then follows it.
int RunOnCoordinator(const IdentifyFlags& flags, const v1::IdentificationSpec& spec) {
  absl::StatusOr<v1::IdentificationSpec> inlined = id::InlineRecords(spec, Directory(flags.spec));
  if (!inlined.ok()) return Fail(kVerb, inlined.status(), kExitUsage);
  absl::StatusOr<id::IdentificationProblem> problem = id::ProblemFromSpec(*inlined, "");
  if (!problem.ok()) return Fail(kVerb, problem.status(), kExitUsage);
  if (absl::Status s = id::ValidateProblem(*problem); !s.ok()) return Fail(kVerb, s, kExitUsage);
  v1::StudySpec study_spec;
  study_spec.set_name(spec.name().empty() ? BaseName(flags.spec) : spec.name());
  *study_spec.mutable_algorithm()->mutable_identification() = *std::move(inlined);
  StudiesClient client(flags.coordinator);
  absl::StatusOr<v1::Study> study = client.Create(study_spec);
  if (!study.ok()) {
    return Fail(kVerb, study.status(),
                absl::IsInvalidArgument(study.status()) ? kExitUsage : kExitFailure);
  }
  std::cerr << "study " << study->id() << std::endl;
  if (flags.detach) {
    std::cout << study->id() << std::endl;
    return kExitOk;
  }
  // The study's progress as offline progress prints: JSON lines with --json, a live line on
  // a terminal.
  FollowOutput progress;
  progress.out = flags.quiet ? nullptr : &std::cerr;
  progress.json = flags.json;
  progress.live = Progress::ModeFor(flags.quiet, flags.json) == Progress::Mode::kLive;
  absl::StatusOr<v1::ProgressEvent> last = FollowStudy(client, study->id(), progress);
  if (!last.ok()) return Fail(kVerb, last.status(), kExitFailure);
  return PrintStudyResult(flags, client, study->id(), flags.spec);
}

int RunIdentify(const IdentifyFlags& flags) {
  if (flags.spec.empty() == flags.study.empty()) {
    return Fail(kVerb, absl::InvalidArgumentError("give a spec file or --study ID (one of them)"),
                kExitUsage);
  }
  if (flags.detach && flags.coordinator.empty()) {
    return Fail(kVerb, absl::InvalidArgumentError("--detach: needs --coordinator"), kExitUsage);
  }
  if (!flags.study.empty()) {
    if (flags.detach) {
      return Fail(kVerb, absl::InvalidArgumentError("--detach: not with --study"), kExitUsage);
    }
    StudiesClient client(flags.coordinator.empty()
                             ? EnvOr("SPRUNG_COORDINATOR", "127.0.0.1:7070")
                             : flags.coordinator);
    return PrintStudyResult(flags, client, flags.study, "");
  }
  v1::IdentificationSpec spec;
  if (absl::Status s = ReadMessageFile(flags.spec, &spec); !s.ok()) {
    return Fail(kVerb, s, kExitUsage);
  }
  return flags.coordinator.empty() ? RunOffline(flags, spec) : RunOnCoordinator(flags, spec);
}

}  // namespace

Verb AddIdentifyVerb(CLI::App& app) {
  auto flags = std::make_shared<IdentifyFlags>();
  CLI::App* command = app.add_subcommand(
      "identify",
      "identify model parameters and missing effects from measured records (offline, or as a "
      "study on a coordinator)");
  command->add_option("spec", flags->spec, "IdentificationSpec (YAML or JSON)");
  command->add_flag("--json", flags->json, "print the result as JSON");
  command->add_option("--report", flags->report, "write a self-contained HTML report here");
  command->add_option("--threads", flags->threads,
                      "simulation threads, offline (default: all cores)");
  command->add_flag("--quiet", flags->quiet, "no progress on stderr");
  command->add_option("--coordinator", flags->coordinator,
                      "run as a study on this coordinator HOST:PORT instead of offline (with "
                      "--study: env SPRUNG_COORDINATOR, default 127.0.0.1:7070)");
  command->add_option("--study", flags->study,
                      "print the result of this finished identification study (no spec)");
  command->add_flag("--detach", flags->detach,
                    "with --coordinator: print the study id and return after submitting");
  return {command, [flags] { return RunIdentify(*flags); }};
}

}  // namespace sprung::cli
