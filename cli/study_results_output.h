// Printing a study's stored analyses (weighting table, DOE fit, sweep table, validation
// report) and decisions, for `sprung results`, `sprung show` and `sprung decide`.
#ifndef SPRUNG_CLI_STUDY_RESULTS_OUTPUT_H_
#define SPRUNG_CLI_STUDY_RESULTS_OUTPUT_H_

#include <ostream>

#include "nlohmann/json.hpp"
#include "sprung/v1/studies.pb.h"

namespace sprung::cli {

// {"study_id", "analyses": [{"kind", "result"}], "decisions": [{"method", "spec", "ranking"}]}
// with the stored JSON as JSON.
nlohmann::json ResultsToJson(const v1::StudyResults& results);

void PrintResults(const v1::StudyResults& results, std::ostream& out);
void PrintDecision(const v1::Decision& decision, std::ostream& out);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_STUDY_RESULTS_OUTPUT_H_
