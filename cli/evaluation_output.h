// Printing what `simulate` and `evaluate` got back: a table or JSON on stdout, the recorded
// series as CSV, failed candidates on stderr. Shared so both verbs print identically.
//
// JSON shape (keys are stable; numbers are JSON numbers; non-finite numbers print as null):
//   {"model": "quarter_car", "worker": "local" | "host:port",
//    "evaluations": [{"candidate_id": "cli", "status": "OK" | "INVALID" | "FAILED",
//                     "message": "", "sim_seconds": 0.01, "metrics": {"name": 1.23, ...}}]}
#ifndef SPRUNG_CLI_EVALUATION_OUTPUT_H_
#define SPRUNG_CLI_EVALUATION_OUTPUT_H_

#include <ostream>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "cli/request_flags.h"
#include "nlohmann/json.hpp"
#include "sprung/v1/simulator.pb.h"

namespace sprung::cli {

nlohmann::json EvaluationsToJson(const v1::EvaluateRequest& request,
                                 const v1::EvaluateResponse& response);

void PrintEvaluationTable(const v1::EvaluateResponse& response, std::ostream& out);

// "time" then one column per series of `evaluation` ("output", or "scenario/output" when the
// series span several scenarios). INVALID_ARGUMENT when the series have different rates or there
// are none; the file is written to a temporary name and renamed so a failure leaves nothing behind.
absl::Status WriteSeriesCsv(const v1::Evaluation& evaluation, const std::string& path);

// Evaluates `request` in this process (worker::EvaluateInProcess), with progress per candidate
// on stderr as `flags.quiet` and `flags.json` say (cli/progress.h).
absl::StatusOr<v1::EvaluateResponse> EvaluateHere(std::string_view verb,
                                                  const RequestFlags& flags,
                                                  const v1::EvaluateRequest& request);

// Prints the response as --json or a table, writes --output-csv, reports candidates that are
// not OK on stderr. Returns kExitOk when every candidate is OK, kExitFailure otherwise.
int ReportEvaluations(std::string_view verb, const RequestFlags& flags,
                      const v1::EvaluateRequest& request, const v1::EvaluateResponse& response);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_EVALUATION_OUTPUT_H_
