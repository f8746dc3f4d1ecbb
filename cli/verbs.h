// Every verb of the `sprung` binary; main.cc registers them in this order.
#ifndef SPRUNG_CLI_VERBS_H_
#define SPRUNG_CLI_VERBS_H_

#include "cli/verb.h"

namespace sprung::cli {

Verb AddModelsVerb(CLI::App& app);    // cli/models_verb.cc: the catalogue
Verb AddSimulateVerb(CLI::App& app);  // cli/simulate_verb.cc: one request, in-process
Verb AddEvaluateVerb(CLI::App& app);  // cli/evaluate_verb.cc: one request, through a worker
Verb AddModalVerb(CLI::App& app);     // cli/modal_verb.cc: natural frequencies and modes
Verb AddMetricsVerb(CLI::App& app);   // cli/metrics_verb.cc: ISO 2631-1 figures of a CSV record
// cli/study_verbs.cc: studies on a coordinator.
Verb AddSubmitVerb(CLI::App& app);
Verb AddWatchVerb(CLI::App& app);
Verb AddStudiesVerb(CLI::App& app);
Verb AddShowVerb(CLI::App& app);
Verb AddFrontVerb(CLI::App& app);
Verb AddEvaluationsVerb(CLI::App& app);
Verb AddCancelVerb(CLI::App& app);
Verb AddReportVerb(CLI::App& app);  // cli/report_verb.cc: a self-contained HTML report
// cli/decide_verb.cc: TOPSIS decisions on a study, its stored analyses and decisions.
Verb AddDecideVerb(CLI::App& app);
Verb AddResultsVerb(CLI::App& app);
// Offline analyses (coordinator/analysis): no server.
Verb AddTopsisVerb(CLI::App& app);  // cli/topsis_verb.cc: rank a CSV decision matrix
Verb AddDoeVerb(CLI::App& app);     // cli/doe_verb.cc: design and analyze experiments
Verb AddSweepVerb(CLI::App& app);   // cli/sweep_verb.cc: one-at-a-time sweeps, in-process
Verb AddIdentifyVerb(CLI::App& app);  // cli/identify_verb.cc: identification from measurements
Verb AddIterateVerb(CLI::App& app);   // cli/iterate_verb.cc: virtual iteration of inputs
// cli/completion_verb.cc: a bash completion script from the definitions above.
Verb AddCompletionVerb(CLI::App& app);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_VERBS_H_
