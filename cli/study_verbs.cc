// The study verbs: submit, watch, studies, show (with the stored analyses and decisions),
// front, evaluations, cancel. They talk to a
// coordinator (--coordinator HOST:PORT, or $SPRUNG_COORDINATOR, default 127.0.0.1:7070).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/client/proto_file.h"
#include "cli/client/studies_client.h"
#include "cli/study_follow.h"
#include "cli/study_output.h"
#include "cli/study_results_output.h"
#include "cli/verbs.h"
#include "proto/json/study_json.h"

namespace sprung::cli {
namespace {

struct StudyFlags {
  std::string coordinator;
  std::string id;
  std::string spec_path;
  bool json = false;
  bool csv = false;
  bool watch = false;
  int generation = -1;
  std::string status;
};

void AddCoordinatorFlag(CLI::App* cmd, StudyFlags& f) {
  f.coordinator = EnvOr("SPRUNG_COORDINATOR", "127.0.0.1:7070");
  cmd->add_option("--coordinator", f.coordinator,
                  "coordinator HOST:PORT (env SPRUNG_COORDINATOR; default 127.0.0.1:7070)");
}

// Follows a study to its end: a live line on a terminal, one line per event otherwise, JSON
// lines with --json. Exit 0 when it completed, 1 when it failed or was cancelled.
int Follow(const char* verb, StudiesClient& client, const std::string& id, bool json) {
  FollowOutput output;
  output.out = &std::cout;
  output.json = json;
  output.live = !json && isatty(STDOUT_FILENO);
  absl::StatusOr<v1::ProgressEvent> last = FollowStudy(client, id, output);
  if (!last.ok()) return Fail(verb, last.status(), kExitFailure);
  if (last->state() != v1::COMPLETED) {
    std::cerr << "sprung " << verb << ": study " << id << " ended " << study_json::StateName(last->state())
              << ": " << last->message() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

int RunSubmit(const StudyFlags& f) {
  v1::StudySpec spec;
  absl::Status read = ReadMessageFile(f.spec_path, &spec);
  if (!read.ok()) return Fail("submit", read, kExitUsage);
  StudiesClient client(f.coordinator);
  auto study = client.Create(spec);
  if (!study.ok()) {
    return Fail("submit", study.status(),
                absl::IsInvalidArgument(study.status()) ? kExitUsage : kExitFailure);
  }
  if (f.json) {
    std::cout << study_json::StudyToJson(*study).dump() << std::endl;
  } else {
    std::cout << "submitted " << study->id() << " (" << study->evaluations_total()
              << " evaluations)" << std::endl;
  }
  if (!f.watch) return kExitOk;
  const int code = Follow("submit", client, study->id(), f.json);
  if (code == kExitOk && !f.json) {
    auto front = client.Front(study->id());
    if (front.ok()) PrintFrontTable(*front, std::cout);
  }
  return code;
}

int RunWatch(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  return Follow("watch", client, f.id, f.json);
}

int RunStudies(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  auto list = client.List();
  if (!list.ok()) return Fail("studies", list.status(), kExitFailure);
  if (f.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : *list) out.push_back(study_json::StudyToJson(s));
    std::cout << out.dump(2) << std::endl;
  } else {
    PrintStudyTable(*list, std::cout);
  }
  return kExitOk;
}

int RunShow(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  auto study = client.Get(f.id);
  if (!study.ok()) return Fail("show", study.status(), kExitFailure);
  auto front = client.Front(f.id);
  if (!front.ok()) return Fail("show", front.status(), kExitFailure);
  auto results = client.Results(f.id);
  if (!results.ok()) return Fail("show", results.status(), kExitFailure);
  if (f.json) {
    nlohmann::json out = study_json::StudyToJson(*study);
    out["spec"] = nlohmann::json::parse(MessageToJson(study->spec()));
    out["front"] = study_json::FrontToJson(*front);
    const nlohmann::json stored = ResultsToJson(*results);
    out["analyses"] = stored["analyses"];
    out["decisions"] = stored["decisions"];
    std::cout << out.dump(2) << std::endl;
  } else {
    PrintStudyDetails(*study, std::cout);
    PrintFrontTable(*front, std::cout);
    PrintResults(*results, std::cout);
  }
  return kExitOk;
}

int RunFront(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  auto front = client.Front(f.id, f.generation);
  if (!front.ok()) return Fail("front", front.status(), kExitFailure);
  if (f.json) {
    std::cout << study_json::FrontToJson(*front).dump(2) << std::endl;
  } else if (f.csv) {
    PrintFrontCsv(*front, std::cout);
  } else {
    PrintFrontTable(*front, std::cout);
  }
  return kExitOk;
}

int RunEvaluations(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  auto evals = client.Evaluations(f.id, f.generation, f.status);
  if (!evals.ok()) return Fail("evaluations", evals.status(), kExitFailure);
  if (f.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : *evals) out.push_back(study_json::EvaluationToJson(e));
    std::cout << out.dump(2) << std::endl;
  } else {
    PrintEvaluationsCsv(*evals, std::cout);
  }
  return kExitOk;
}

int RunCancel(const StudyFlags& f) {
  StudiesClient client(f.coordinator);
  auto study = client.Cancel(f.id);
  if (!study.ok()) return Fail("cancel", study.status(), kExitFailure);
  if (f.json) {
    std::cout << study_json::StudyToJson(*study).dump() << std::endl;
  } else {
    std::cout << study->id() << " " << study_json::StateName(study->state()) << "\n";
  }
  return kExitOk;
}

// Declares a verb taking a study id and the shared flags.
Verb IdVerb(CLI::App& app, const char* name, const char* help, int (*run)(const StudyFlags&),
            const std::function<void(CLI::App*, StudyFlags&)>& extra = nullptr) {
  auto f = std::make_shared<StudyFlags>();
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("id", f->id, "study id")->required();
  AddCoordinatorFlag(cmd, *f);
  cmd->add_flag("--json", f->json, "machine-readable output");
  if (extra) extra(cmd, *f);
  return {cmd, [f, run] { return run(*f); }};
}

}  // namespace

Verb AddSubmitVerb(CLI::App& app) {
  auto f = std::make_shared<StudyFlags>();
  CLI::App* cmd = app.add_subcommand("submit", "submit a study spec (YAML or JSON)");
  cmd->add_option("spec", f->spec_path, "study spec file")->required();
  AddCoordinatorFlag(cmd, *f);
  cmd->add_flag("--watch", f->watch, "follow the study to its end");
  cmd->add_flag("--json", f->json, "machine-readable output (JSON lines with --watch)");
  return {cmd, [f] { return RunSubmit(*f); }};
}

Verb AddWatchVerb(CLI::App& app) {
  return IdVerb(app, "watch", "follow a study's progress to its end", RunWatch);
}

Verb AddStudiesVerb(CLI::App& app) {
  auto f = std::make_shared<StudyFlags>();
  CLI::App* cmd = app.add_subcommand("studies", "list studies");
  AddCoordinatorFlag(cmd, *f);
  cmd->add_flag("--json", f->json, "machine-readable output");
  return {cmd, [f] { return RunStudies(*f); }};
}

Verb AddShowVerb(CLI::App& app) {
  return IdVerb(app, "show", "a study's state, spec summary and front", RunShow);
}

Verb AddFrontVerb(CLI::App& app) {
  return IdVerb(app, "front", "a study's Pareto front (or best design)", RunFront,
                [](CLI::App* cmd, StudyFlags& f) {
                  cmd->add_flag("--csv", f.csv, "CSV output");
                  cmd->add_option("--generation", f.generation, "that generation's front");
                });
}

Verb AddEvaluationsVerb(CLI::App& app) {
  return IdVerb(app, "evaluations", "a study's stored evaluations (CSV, or --json)",
                RunEvaluations, [](CLI::App* cmd, StudyFlags& f) {
                  cmd->add_flag("--csv", f.csv, "CSV output (the default)");
                  cmd->add_option("--generation", f.generation, "only this generation");
                  cmd->add_option("--status", f.status, "only this status: ok, invalid, failed");
                });
}

Verb AddCancelVerb(CLI::App& app) {
  return IdVerb(app, "cancel", "stop a running study (what was evaluated stays)", RunCancel);
}

}  // namespace sprung::cli
