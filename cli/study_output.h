// Printing studies, progress, fronts and evaluations for the study verbs: readable tables and
// CSV; --json uses the wire types' JSON views (proto/json/study_json.h). Shared by submit,
// watch, studies, show, front and evaluations.
#ifndef SPRUNG_CLI_STUDY_OUTPUT_H_
#define SPRUNG_CLI_STUDY_OUTPUT_H_

#include <ostream>
#include <string>
#include <vector>

#include "sprung/v1/studies.pb.h"

namespace sprung::cli {

void PrintStudyTable(const std::vector<v1::Study>& studies, std::ostream& out);
void PrintStudyDetails(const v1::Study& study, std::ostream& out);
// One line: "gen 12  1200/10000 evals  3 failed  front 40  hv 118.2  950 eval/s  eta 9s".
std::string ProgressLine(const v1::ProgressEvent& event);
// A header row of parameter, objective and metric names, then one row per point/evaluation.
void PrintFrontCsv(const v1::ParetoFront& front, std::ostream& out);
void PrintFrontTable(const v1::ParetoFront& front, std::ostream& out);
void PrintEvaluationsCsv(const std::vector<v1::StoredEvaluation>& evaluations, std::ostream& out);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_STUDY_OUTPUT_H_
