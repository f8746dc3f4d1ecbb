#include "coordinator/identification/result_json.h"

#include <cmath>

namespace sprung::coordinator::identification {
namespace {

// NaN and infinities are not JSON: null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The step's model as a ModelSpec-shaped object (fixed element roles included), so the
// identified model can be reused in a request with the step's parameter values.
nlohmann::json ModelJson(const sim::ModelSpec& m) {
  nlohmann::json connections = nlohmann::json::array();
  for (const sim::ConnectionSpec& c : m.connections) {
    nlohmann::json elements = nlohmann::json::array();
    for (const sim::ElementSpec& e : c.elements) {
      elements.push_back({{"type", e.type}, {"name", e.name}, {"parameters", e.parameters}});
    }
    connections.push_back(
        {{"name", c.name}, {"replace_defaults", c.replace_defaults}, {"elements", elements}});
  }
  return {{"topology", m.topology}, {"connections", connections}, {"parameters", m.parameters}};
}

nlohmann::json StepJson(const Step& s, bool with_series) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterEstimate& p : s.fit.parameters) {
    parameters.push_back({{"name", p.name},
                          {"value", Number(p.value)},
                          {"std_error", Number(p.std_error)},
                          {"lower", p.lower},
                          {"upper", p.upper}});
  }
  nlohmann::json correlation = nlohmann::json::array();
  for (const std::vector<double>& row : s.fit.correlation) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(Number(v));
    correlation.push_back(r);
  }
  nlohmann::json moved = nlohmann::json::object();
  for (const auto& [name, rel] : s.moved) moved[name] = Number(rel);
  nlohmann::json candidates = nlohmann::json::array();
  for (const CandidateScore& c : s.candidates) {
    candidates.push_back({{"effect", c.effect},
                          {"description", c.description},
                          {"screened_error", Number(c.screened_error)},
                          {"explained", Number(c.explained)},
                          {"refitted", c.refitted},
                          {"fit_error", Number(c.fit_error)},
                          {"validation_error", Number(c.validation_error)},
                          {"delta_bic", Number(c.delta_bic)},
                          {"accepted", c.accepted},
                          {"verdict", c.verdict}});
  }
  nlohmann::json j = {{"index", s.index},
                      {"effect", s.effect},
                      {"description", s.description},
                      {"fit_error", Number(s.fit.fit_error)},
                      {"validation_error", Number(s.fit.validation_error)},
                      {"bic", Number(s.fit.bic)},
                      {"delta_bic", Number(s.delta_bic)},
                      {"n", s.fit.n},
                      {"k", s.fit.k},
                      {"condition", Number(s.fit.condition)},
                      {"lm_iterations", s.fit.lm_iterations},
                      {"evaluations", s.evaluations},
                      {"parameters", parameters},
                      {"correlation", correlation},
                      {"warnings", s.fit.warnings},
                      {"moved", moved},
                      {"model", ModelJson(s.model)},
                      {"candidates", candidates}};
  if (with_series) {
    const Diagnosis& d = s.diagnosis;
    j["diagnosis"] = {{"sample_rate", d.sample_rate},
                      {"measured", d.measured},
                      {"simulated", d.simulated},
                      {"residual", d.residual},
                      {"frequency", d.frequency},
                      {"residual_psd", d.residual_psd},
                      {"measured_psd", d.measured_psd},
                      {"deflection", d.deflection},
                      {"velocity", d.velocity}};
  }
  return j;
}

}  // namespace

nlohmann::json ResultToJson(const IdentificationResult& result, bool with_series) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Step& s : result.steps) steps.push_back(StepJson(s, with_series));
  return {{"name", result.name},
          {"effects", result.effects},
          {"initial_validation_error", Number(result.initial_validation_error)},
          {"final_validation_error", Number(result.final_validation_error)},
          {"evaluations", result.evaluations},
          {"steps", steps}};
}

}  // namespace sprung::coordinator::identification
