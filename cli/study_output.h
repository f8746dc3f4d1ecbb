// Printing studies, progress, fronts and evaluations for the study verbs: readable tables,
// --json with stable keys and numbers as JSON numbers (not protobuf's int64-as-string), and
// CSV. Shared by submit, watch, studies, show, front and evaluations.
#ifndef SPRUNG_CLI_STUDY_OUTPUT_H_
#define SPRUNG_CLI_STUDY_OUTPUT_H_

#include <ostream>
#include <string>

#include "nlohmann/json.hpp"
#include "sprung/v1/studies.pb.h"

namespace sprung::cli {

std::string StateName(v1::StudyState state);  // "completed", ...
bool IsTerminal(v1::StudyState state);

// {"id", "name", "owner", "state", "message", "evaluations_done", "evaluations_failed",
//  "evaluations_total", "generation", "created_at_ms", "started_at_ms", "finished_at_ms"}
nlohmann::json StudyToJson(const v1::Study& study);
// {"study_id", "state", "generation", "evaluations_done", "evaluations_total",
//  "evaluations_failed", "best_objective" (or null), "front_size", "hypervolume",
//  "evaluations_per_second", "eta_seconds", "message"}
nlohmann::json ProgressToJson(const v1::ProgressEvent& event);
// {"study_id", "generation", "hypervolume", "objective_names", "points": [{"eval_id",
//  "params", "objectives", "metrics"}]}
nlohmann::json FrontToJson(const v1::ParetoFront& front);
nlohmann::json EvaluationToJson(const v1::StoredEvaluation& evaluation);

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
