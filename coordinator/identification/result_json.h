// The identification result as JSON with stable keys (docs/identification.md lists them):
// {"name", "effects", "initial_validation_error", "final_validation_error", "evaluations",
//  "steps": [{"index", "effect", "description", "fit_error", "validation_error", "bic",
//             "delta_bic", "n", "k", "condition", "parameters": [{"name", "value",
//             "std_error", "lower", "upper"}], "correlation", "warnings", "moved": {name: rel},
//             "model": {"topology", "connections", "parameters"} (fixed values),
//             "candidates": [{"effect", "description", "screened_error", "explained",
//             "refitted", "fit_error", "validation_error", "delta_bic", "accepted",
//             "verdict"}]}]}
// Series (diagnosis) are left out unless `with_series`. Pure; thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_RESULT_JSON_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_RESULT_JSON_H_

#include "coordinator/identification/identify.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator::identification {

nlohmann::json ResultToJson(const IdentificationResult& result, bool with_series = false);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_RESULT_JSON_H_
