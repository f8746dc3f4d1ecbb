#include "coordinator/identification/io/result_json.h"

#include <cmath>
#include <map>
#include <memory>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/identification/io/json_reader.h"
#include "google/protobuf/util/json_util.h"
#include "worker/service/convert.h"

namespace sprung::coordinator::identification {
namespace {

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
  nlohmann::json out = {
      {"topology", m.topology}, {"connections", connections}, {"parameters", m.parameters}};
  // A defined model carries its definition, in the protobuf JSON mapping a spec uses.
  if (m.definition != nullptr) {
    std::string text;
    google::protobuf::util::JsonPrintOptions options;
    options.preserve_proto_field_names = true;
    (void)google::protobuf::util::MessageToJsonString(worker::ToProto(*m.definition), &text,
                                                      options);
    out["definition"] = nlohmann::json::parse(text);
  }
  return out;
}

}  // namespace

nlohmann::json StepToJson(const Step& s, bool with_series) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterEstimate& p : s.fit.parameters) {
    parameters.push_back({{"name", p.name},
                          {"value", JsonNumber(p.value)},
                          {"std_error", JsonNumber(p.std_error)},
                          {"lower", p.lower},
                          {"upper", p.upper}});
  }
  nlohmann::json correlation = nlohmann::json::array();
  for (const std::vector<double>& row : s.fit.correlation) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(JsonNumber(v));
    correlation.push_back(r);
  }
  nlohmann::json moved = nlohmann::json::object();
  for (const auto& [name, rel] : s.moved) moved[name] = JsonNumber(rel);
  nlohmann::json candidates = nlohmann::json::array();
  for (const CandidateScore& c : s.candidates) {
    candidates.push_back({{"effect", c.effect},
                          {"description", c.description},
                          {"screened_error", JsonNumber(c.screened_error)},
                          {"explained", JsonNumber(c.explained)},
                          {"refitted", c.refitted},
                          {"fit_error", JsonNumber(c.fit_error)},
                          {"validation_error", JsonNumber(c.validation_error)},
                          {"delta_bic", JsonNumber(c.delta_bic)},
                          {"accepted", c.accepted},
                          {"verdict", c.verdict}});
  }
  nlohmann::json constraints = nlohmann::json::array();
  for (const LimitCheck& c : s.fit.constraints) {
    constraints.push_back({{"name", c.name},
                           {"value", JsonNumber(c.value)},
                           {"bound", JsonNumber(c.bound)},
                           {"at_least", c.at_least},
                           {"violation", JsonNumber(c.violation)}});
  }
  nlohmann::json j = {{"index", s.index},
                      {"effect", s.effect},
                      {"removed", s.removed},
                      {"description", s.description},
                      {"fit_error", JsonNumber(s.fit.fit_error)},
                      {"validation_error", JsonNumber(s.fit.validation_error)},
                      {"bic", JsonNumber(s.fit.bic)},
                      {"delta_bic", JsonNumber(s.delta_bic)},
                      {"n", s.fit.n},
                      {"k", s.fit.k},
                      {"condition", JsonNumber(s.fit.condition)},
                      {"lm_iterations", s.fit.lm_iterations},
                      {"evaluations", s.evaluations},
                      {"parameters", parameters},
                      {"correlation", correlation},
                      {"warnings", s.fit.warnings},
                      {"constraints", constraints},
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
                      {"velocity", d.velocity},
                      {"validation_measured", d.validation_measured},
                      {"validation_simulated", d.validation_simulated}};
  }
  return j;
}

nlohmann::json StructureToJson(const RemainingStructure& s) {
  nlohmann::json numbers = nlohmann::json::array();
  for (double v : s.noise.rms) numbers.push_back(JsonNumber(v));
  const ResidualForceMap& m = s.map;
  return {{"summary", s.summary},
          {"noise_estimated", s.noise.estimated},
          {"noise_floor", JsonNumber(s.noise.error)},
          {"noise_rms", numbers},
          {"noise_band", {JsonNumber(s.noise.f_low), JsonNumber(s.noise.f_high)}},
          {"noise_slope", JsonNumber(s.noise.slope)},
          {"noise_upper_bound", s.noise.upper_bound},
          {"validation_error", JsonNumber(s.validation_error)},
          {"ratio", JsonNumber(s.ratio)},
          {"remains", s.remains},
          {"excess", JsonNumber(s.excess)},
          {"mapped", s.mapped},
          {"map_fit_error", JsonNumber(s.map_fit_error)},
          {"map_validation_error", JsonNumber(s.map_validation_error)},
          {"where", s.where},
          {"evaluations", s.evaluations},
          {"map",
           {{"deflection", m.deflection},
            {"rate", m.rate},
            {"force", m.force},
            {"by_deflection", m.by_deflection},
            {"by_rate", m.by_rate},
            {"samples", m.samples}}}};
}

nlohmann::json ResultToJson(const IdentificationResult& result, bool with_series) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Step& s : result.steps) steps.push_back(StepToJson(s, with_series));
  return {{"name", result.name},
          {"effects", result.effects},
          {"initial_validation_error", JsonNumber(result.initial_validation_error)},
          {"final_validation_error", JsonNumber(result.final_validation_error)},
          {"evaluations", result.evaluations},
          {"structure", StructureToJson(result.structure)},
          {"steps", steps}};
}

namespace {

std::map<std::string, double> ToMap(const std::vector<std::pair<std::string, double>>& pairs) {
  return {pairs.begin(), pairs.end()};
}

sim::ModelSpec ModelFromJson(JsonReader& in, const nlohmann::json& j, const std::string& path) {
  sim::ModelSpec m;
  m.topology = in.String(j, path, "topology");
  in.Array(j, path, "connections", [&](const nlohmann::json& c, const std::string& at) {
    sim::ConnectionSpec connection;
    connection.name = in.String(c, at, "name");
    connection.replace_defaults = in.Bool(c, at, "replace_defaults");
    in.Array(c, at, "elements", [&](const nlohmann::json& e, const std::string& e_at) {
      connection.elements.push_back({in.String(e, e_at, "type"), in.String(e, e_at, "name"),
                                     ToMap(in.NumberMap(e, e_at, "parameters"))});
    });
    m.connections.push_back(std::move(connection));
  });
  m.parameters = ToMap(in.NumberMap(j, path, "parameters"));
  if (j.is_object() && j.contains("definition")) {
    v1::ModelDefinition definition;
    const auto parsed =
        google::protobuf::util::JsonStringToMessage(j["definition"].dump(), &definition);
    if (!parsed.ok()) {
      in.Invalid(absl::StrCat(path, ".definition"), std::string(parsed.message()));
    } else {
      m.definition = std::make_shared<const sim::ModelDefinition>(worker::ToSim(definition));
    }
  }
  return m;
}

}  // namespace

Step StepFromJson(JsonReader& in, const nlohmann::json& j, const std::string& path) {
  Step s;
  s.index = in.Int(j, path, "index");
  s.effect = in.String(j, path, "effect");
  // Results stored before backward elimination have no removals.
  if (j.is_object() && j.contains("removed")) s.removed = in.Bool(j, path, "removed");
  s.description = in.String(j, path, "description");
  s.fit.fit_error = in.Double(j, path, "fit_error");
  s.fit.validation_error = in.Double(j, path, "validation_error");
  s.fit.bic = in.Double(j, path, "bic");
  s.delta_bic = in.Double(j, path, "delta_bic");
  s.fit.n = in.Int(j, path, "n");
  s.fit.k = in.Int(j, path, "k");
  s.fit.condition = in.Double(j, path, "condition");
  s.fit.lm_iterations = in.Int(j, path, "lm_iterations");
  s.evaluations = in.Int(j, path, "evaluations");
  in.Array(j, path, "parameters", [&](const nlohmann::json& p, const std::string& at) {
    ParameterEstimate e;
    e.name = in.String(p, at, "name");
    e.value = in.Double(p, at, "value");
    e.std_error = in.Double(p, at, "std_error");
    e.lower = in.Double(p, at, "lower");
    e.upper = in.Double(p, at, "upper");
    s.fit.parameters.push_back(std::move(e));
  });
  in.Array(j, path, "correlation", [&](const nlohmann::json& row, const std::string& at) {
    s.fit.correlation.push_back(in.Doubles(row, at));
  });
  s.fit.warnings = in.Strings(j, path, "warnings");
  // Results stored before constraints existed have none.
  if (j.is_object() && j.contains("constraints")) {
    in.Array(j, path, "constraints", [&](const nlohmann::json& c, const std::string& at) {
      s.fit.constraints.push_back({in.String(c, at, "name"), in.Double(c, at, "value"),
                                   in.Double(c, at, "bound"), in.Bool(c, at, "at_least"),
                                   in.Double(c, at, "violation")});
    });
  }
  s.moved = in.NumberMap(j, path, "moved");
  if (const nlohmann::json* model = in.Member(j, path, "model")) {
    s.model = ModelFromJson(in, *model, absl::StrCat(path, ".model"));
  }
  in.Array(j, path, "candidates", [&](const nlohmann::json& c, const std::string& at) {
    CandidateScore score;
    score.effect = in.String(c, at, "effect");
    score.description = in.String(c, at, "description");
    score.screened_error = in.Double(c, at, "screened_error");
    score.explained = in.Double(c, at, "explained");
    score.refitted = in.Bool(c, at, "refitted");
    score.fit_error = in.Double(c, at, "fit_error");
    score.validation_error = in.Double(c, at, "validation_error");
    score.delta_bic = in.Double(c, at, "delta_bic");
    score.accepted = in.Bool(c, at, "accepted");
    score.verdict = in.String(c, at, "verdict");
    s.candidates.push_back(std::move(score));
  });
  // Series are there only when written with_series.
  if (j.is_object() && j.contains("diagnosis")) {
    const nlohmann::json& d = j["diagnosis"];
    const std::string at = absl::StrCat(path, ".diagnosis");
    Diagnosis& out = s.diagnosis;
    out.sample_rate = in.Double(d, at, "sample_rate");
    out.measured = in.Doubles(d, at, "measured");
    out.simulated = in.Doubles(d, at, "simulated");
    out.residual = in.Doubles(d, at, "residual");
    out.frequency = in.Doubles(d, at, "frequency");
    out.residual_psd = in.Doubles(d, at, "residual_psd");
    out.measured_psd = in.Doubles(d, at, "measured_psd");
    out.deflection = in.Doubles(d, at, "deflection");
    out.velocity = in.Doubles(d, at, "velocity");
    out.validation_measured = in.Doubles(d, at, "validation_measured");
    out.validation_simulated = in.Doubles(d, at, "validation_simulated");
  }
  return s;
}

namespace {

RemainingStructure StructureFromJson(JsonReader& in, const nlohmann::json& j) {
  const std::string path = "structure";
  RemainingStructure s;
  s.summary = in.String(j, path, "summary");
  s.noise.estimated = in.Bool(j, path, "noise_estimated");
  s.noise.error = in.Double(j, path, "noise_floor");
  s.noise.rms = in.Doubles(j, path, "noise_rms");
  const std::vector<double> band = in.Doubles(j, path, "noise_band");
  if (band.size() == 2) {
    s.noise.f_low = band[0];
    s.noise.f_high = band[1];
  }
  s.noise.slope = in.Double(j, path, "noise_slope");
  s.noise.upper_bound = in.Bool(j, path, "noise_upper_bound");
  s.validation_error = in.Double(j, path, "validation_error");
  s.ratio = in.Double(j, path, "ratio");
  s.remains = in.Bool(j, path, "remains");
  s.excess = in.Double(j, path, "excess");
  s.mapped = in.Bool(j, path, "mapped");
  s.map_fit_error = in.Double(j, path, "map_fit_error");
  s.map_validation_error = in.Double(j, path, "map_validation_error");
  s.where = in.String(j, path, "where");
  s.evaluations = in.Int(j, path, "evaluations");
  if (const nlohmann::json* m = in.Member(j, path, "map")) {
    const std::string at = "structure.map";
    ResidualForceMap& map = s.map;
    map.deflection = in.Doubles(*m, at, "deflection");
    map.rate = in.Doubles(*m, at, "rate");
    in.Array(*m, at, "force", [&](const nlohmann::json& row, const std::string& where) {
      map.force.push_back(in.Doubles(row, where));
    });
    map.by_deflection = in.Doubles(*m, at, "by_deflection");
    map.by_rate = in.Doubles(*m, at, "by_rate");
    in.Array(*m, at, "samples", [&](const nlohmann::json& row, const std::string& where) {
      map.samples.push_back(in.Doubles(row, where));
    });
  }
  return s;
}

}  // namespace

absl::StatusOr<IdentificationResult> ResultFromJson(const nlohmann::json& j) {
  JsonReader in;
  IdentificationResult r;
  if (!j.is_object()) return absl::InvalidArgumentError("result: not an object");
  r.name = in.String(j, "", "name");
  r.effects = in.Strings(j, "", "effects");
  r.initial_validation_error = in.Double(j, "", "initial_validation_error");
  r.final_validation_error = in.Double(j, "", "final_validation_error");
  r.evaluations = in.Int(j, "", "evaluations");
  // Results stored before the remaining-structure check have none.
  if (j.contains("structure")) r.structure = StructureFromJson(in, j["structure"]);
  in.Array(j, "", "steps", [&](const nlohmann::json& s, const std::string& at) {
    r.steps.push_back(StepFromJson(in, s, at));
  });
  SPRUNG_RETURN_IF_ERROR(in.status());
  return r;
}

}  // namespace sprung::coordinator::identification
