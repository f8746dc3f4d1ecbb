// The identification result as JSON with stable keys (docs/identification.md lists them):
// {"name", "effects", "initial_validation_error", "final_validation_error", "evaluations",
//  "structure": {"summary", "noise_estimated", "noise_floor", "noise_rms", "noise_band",
//                "noise_slope", "noise_upper_bound", "validation_error", "ratio", "remains", "excess", "mapped", "map_fit_error",
//                "map_validation_error", "where", "evaluations", "map": {"deflection", "rate",
//                "force", "by_deflection", "by_rate", "samples"}},
//  "steps": [{"index", "effect", "removed", "description", "fit_error", "validation_error", "bic",
//             "delta_bic", "n", "k", "condition", "parameters": [{"name", "value",
//             "std_error", "lower", "upper"}], "correlation", "warnings",
//             "constraints": [{"name", "value", "bound", "at_least", "violation"}],
//             "moved": {name: rel},
//             "model": {"topology", "connections", "parameters"} (fixed values),
//             "candidates": [{"effect", "description", "screened_error", "explained",
//             "refitted", "fit_error", "validation_error", "delta_bic", "accepted",
//             "verdict"}],
//             "diagnosis": {"sample_rate", "measured", "simulated", "residual", "frequency",
//             "residual_psd", "measured_psd", "deflection", "velocity", "validation_measured",
//             "validation_simulated"}}]}
// Series (diagnosis) are left out unless `with_series`. Non-finite numbers are null. Pure;
// thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESULT_JSON_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESULT_JSON_H_

#include "absl/status/statusor.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/json_reader.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator::identification {

nlohmann::json ResultToJson(const IdentificationResult& result, bool with_series = false);

// The "structure" object: what the final model still misses.
nlohmann::json StructureToJson(const RemainingStructure& structure);

// One step's object of "steps" (the coordinator stores it after every completed step).
nlohmann::json StepToJson(const Step& step, bool with_series);

// The inverse of StepToJson, reading at `path` ("steps[2]"); errors go to `in`.
Step StepFromJson(JsonReader& in, const nlohmann::json& j, const std::string& path);

// The inverse of ResultToJson(result, true), for reports and the CLI's output of a result
// stored by the coordinator: null numbers read back as NaN, "moved" comes back in key order,
// and a step without "diagnosis" (written without series) gets empty series.
// INVALID_ARGUMENT naming the path: "steps[2].fit_error: missing".
absl::StatusOr<IdentificationResult> ResultFromJson(const nlohmann::json& j);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESULT_JSON_H_
