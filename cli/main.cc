// sprung: the command-line client. main only wires the verbs (cli/verbs.h) into CLI11.
#include <iostream>
#include <vector>

#include "cli/verbs.h"
#include "common/version/version.h"

int main(int argc, char** argv) {
  using namespace sprung::cli;
  // Named, so that --help prints "Usage: sprung ..." however the binary was invoked.
  CLI::App app{"sprung: suspension and ride-comfort optimisation", "sprung"};
  app.set_version_flag("--version", sprung::VersionLine("sprung"), "print the version and exit");
  app.require_subcommand(1);
  const std::vector<Verb> verbs = {
      AddModelsVerb(app),
      AddSimulateVerb(app),
      AddEvaluateVerb(app),
      AddModalVerb(app),
      AddMetricsVerb(app),
      AddSubmitVerb(app),
      AddWatchVerb(app),
      AddStudiesVerb(app),
      AddShowVerb(app),
      AddFrontVerb(app),
      AddEvaluationsVerb(app),
      AddCancelVerb(app),
      AddReportVerb(app),
      AddDecideVerb(app),
      AddResultsVerb(app),
      AddTopsisVerb(app),
      AddDoeVerb(app),
      AddSweepVerb(app),
      AddIdentifyVerb(app),
      AddIterateVerb(app),
      AddCompletionVerb(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is usage.
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  for (const Verb& verb : verbs) {
    if (verb.command->parsed()) return verb.run();
  }
  return kExitUsage;  // unreachable: require_subcommand(1)
}
