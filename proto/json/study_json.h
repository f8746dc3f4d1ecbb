// The JSON views of the Studies wire types: one set of stable keys for `sprung --json`, the
// coordinator's HTTP API and the dashboard. Numbers are JSON numbers (not protobuf's
// int64-as-string); a non-finite double is null. A leaf library: it depends on the generated
// protos and nlohmann_json only, so that the CLI and the coordinator can both use it without
// depending on each other. Pure functions; thread-safe.
#ifndef SPRUNG_PROTO_JSON_STUDY_JSON_H_
#define SPRUNG_PROTO_JSON_STUDY_JSON_H_

#include <string>

#include "nlohmann/json.hpp"
#include "sprung/v1/studies.pb.h"

namespace sprung::study_json {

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
// {"eval_id", "generation", "island", "params", "objectives", "constraints", "metrics",
//  "status", "error", "worker", "sim_ms"}, and "step" when set (identification studies),
//  "prediction": {"mean", "sd"} when set (points a bayesian study's model chose).
nlohmann::json EvaluationToJson(const v1::StoredEvaluation& evaluation);

}  // namespace sprung::study_json

#endif  // SPRUNG_PROTO_JSON_STUDY_JSON_H_
