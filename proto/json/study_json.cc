#include "proto/json/study_json.h"

#include <cmath>
#include <vector>

#include "absl/strings/ascii.h"

namespace sprung::study_json {
namespace {

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

template <typename Map>
nlohmann::json MapToJson(const Map& m) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [k, v] : m) out[k] = Number(v);
  return out;
}

}  // namespace

std::string StateName(v1::StudyState state) {
  return absl::AsciiStrToLower(v1::StudyState_Name(state));
}

bool IsTerminal(v1::StudyState s) {
  return s == v1::COMPLETED || s == v1::FAILED || s == v1::CANCELLED;
}

nlohmann::json StudyToJson(const v1::Study& s) {
  return {{"id", s.id()},
          {"name", s.name()},
          {"owner", s.owner()},
          {"state", StateName(s.state())},
          {"message", s.message()},
          {"evaluations_done", s.evaluations_done()},
          {"evaluations_failed", s.evaluations_failed()},
          {"evaluations_total", s.evaluations_total()},
          {"generation", s.generation()},
          {"created_at_ms", s.created_at_ms()},
          {"started_at_ms", s.started_at_ms()},
          {"finished_at_ms", s.finished_at_ms()}};
}

nlohmann::json ProgressToJson(const v1::ProgressEvent& e) {
  return {{"study_id", e.study_id()},
          {"state", StateName(e.state())},
          {"generation", e.generation()},
          {"evaluations_done", e.evaluations_done()},
          {"evaluations_total", e.evaluations_total()},
          {"evaluations_failed", e.evaluations_failed()},
          {"best_objective", e.has_best_objective() ? Number(e.best_objective()) : nlohmann::json()},
          {"front_size", e.front_size()},
          {"hypervolume", Number(e.hypervolume())},
          {"evaluations_per_second", Number(e.evaluations_per_second())},
          {"eta_seconds", Number(e.eta_seconds())},
          {"message", e.message()}};
}

nlohmann::json EvaluationToJson(const v1::StoredEvaluation& e) {
  nlohmann::json objectives = nlohmann::json::array();
  for (double v : e.objectives()) objectives.push_back(Number(v));
  nlohmann::json constraints = nlohmann::json::array();
  for (double v : e.constraints()) constraints.push_back(Number(v));
  nlohmann::json out = {{"eval_id", e.eval_id()},     {"generation", e.generation()},
                        {"island", e.island()},       {"params", MapToJson(e.params())},
                        {"objectives", objectives},   {"constraints", constraints},
                        {"metrics", MapToJson(e.metrics())}, {"status", e.status()},
                        {"error", e.error()},         {"worker", e.worker()},
                        {"sim_ms", Number(e.sim_ms())}};
  // Only identification studies have one; other evaluations keep their exact old JSON.
  if (e.has_step()) out["step"] = e.step();
  if (e.has_prediction()) {
    nlohmann::json mean = nlohmann::json::array();
    for (double v : e.prediction().mean()) mean.push_back(Number(v));
    nlohmann::json sd = nlohmann::json::array();
    for (double v : e.prediction().sd()) sd.push_back(Number(v));
    out["prediction"] = {{"mean", mean}, {"sd", sd}};
  }
  return out;
}

nlohmann::json FrontToJson(const v1::ParetoFront& f) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : f.points()) {
    nlohmann::json objectives = nlohmann::json::array();
    for (double v : p.objectives()) objectives.push_back(Number(v));
    points.push_back({{"eval_id", p.eval_id()},
                      {"params", MapToJson(p.params())},
                      {"objectives", objectives},
                      {"metrics", MapToJson(p.metrics())}});
  }
  return {{"study_id", f.study_id()},
          {"generation", f.generation()},
          {"hypervolume", Number(f.hypervolume())},
          {"objective_names", std::vector<std::string>(f.objective_names().begin(),
                                                       f.objective_names().end())},
          {"points", points}};
}

}  // namespace sprung::study_json
