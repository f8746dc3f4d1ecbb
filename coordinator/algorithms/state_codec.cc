#include "coordinator/algorithms/state_codec.h"

#include <bit>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "absl/strings/str_cat.h"
#include "common/hex.h"
#include "common/status_macros.h"

namespace sprung::coordinator {

using nlohmann::json;

std::string DoubleToHex(double value) { return WordToHex(std::bit_cast<uint64_t>(value)); }

double DoubleFromHex(const std::string& hex) {
  if (hex.size() != kHexDigitsPerWord) {
    throw std::invalid_argument("double must be 16 hex digits: \"" + hex + "\"");
  }
  const std::optional<uint64_t> bits = WordFromHex(hex);
  if (!bits.has_value()) throw std::invalid_argument("bad hex digit in double \"" + hex + "\"");
  return std::bit_cast<double>(*bits);
}

json DoublesToJson(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(DoubleToHex(v));
  return out;
}

std::vector<double> DoublesFromJson(const json& j) {
  std::vector<double> out;
  // get<> throws type_error unless j is an array of strings.
  for (const std::string& e : j.get<std::vector<std::string>>()) out.push_back(DoubleFromHex(e));
  return out;
}

json IndividualToJson(const Individual& ind) {
  return json{{"id", ind.id},
              {"island", ind.island},
              {"x", DoublesToJson(ind.x)},
              {"ok", ind.ok},
              {"objectives", DoublesToJson(ind.objectives)},
              {"violations", DoublesToJson(ind.violations)},
              {"total_violation", DoubleToHex(ind.total_violation)}};
}

Individual IndividualFromJson(const json& j) {
  Individual ind;
  ind.id = j.at("id").get<int64_t>();
  ind.island = j.at("island").get<int>();
  ind.x = DoublesFromJson(j.at("x"));
  ind.ok = j.at("ok").get<bool>();
  ind.objectives = DoublesFromJson(j.at("objectives"));
  ind.violations = DoublesFromJson(j.at("violations"));
  ind.total_violation = DoubleFromHex(j.at("total_violation").get<std::string>());
  return ind;
}

json CandidateToJson(const CandidatePoint& c) {
  json j{{"id", c.id}, {"generation", c.generation}, {"island", c.island}, {"x", DoublesToJson(c.x)}};
  // Only model-based proposals have one; other algorithms' checkpoints keep their exact bytes.
  if (c.prediction.has_value()) {
    j["prediction"] = json{{"mean", DoublesToJson(c.prediction->mean)},
                           {"sd", DoublesToJson(c.prediction->sd)}};
  }
  return j;
}

CandidatePoint CandidateFromJson(const json& j) {
  CandidatePoint c;
  c.id = j.at("id").get<int64_t>();
  c.generation = j.at("generation").get<int>();
  c.island = j.at("island").get<int>();
  c.x = DoublesFromJson(j.at("x"));
  if (j.contains("prediction")) {
    c.prediction = Prediction{DoublesFromJson(j.at("prediction").at("mean")),
                              DoublesFromJson(j.at("prediction").at("sd"))};
  }
  return c;
}

json ProblemToJson(const Problem& problem) {
  json variables = json::array();
  for (const Variable& v : problem.variables) {
    variables.push_back(json{{"name", v.name},
                             {"lower", DoubleToHex(v.lower)},
                             {"upper", DoubleToHex(v.upper)},
                             {"integer", v.integer},
                             {"levels", DoublesToJson(v.levels)}});
  }
  return json{{"variables", variables},
              {"num_objectives", problem.num_objectives},
              {"num_constraints", problem.num_constraints}};
}

absl::Status RestoreGuard(const std::function<absl::Status()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {  // json::exception or std::invalid_argument
    return absl::InvalidArgumentError(absl::StrCat("checkpoint is malformed: ", e.what()));
  }
}

absl::Status CheckSameOptions(const json& expected, const json& stored) {
  if (expected == stored) return absl::OkStatus();
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    if (!stored.contains(it.key()) || stored.at(it.key()) != it.value()) {
      return absl::InvalidArgumentError(
          absl::StrCat("checkpoint was written with different options: \"", it.key(), "\" is ",
                       stored.contains(it.key()) ? stored.at(it.key()).dump() : "absent",
                       " there and ", it.value().dump(), " here"));
    }
  }
  return absl::InvalidArgumentError("checkpoint was written with different options");
}

absl::StatusOr<Random::State> CheckCheckpointHeader(const json& state, std::string_view format,
                                                    const json& options, const Problem& problem) {
  const std::string stored_format = state.at("format").get<std::string>();
  if (stored_format != format) {
    return absl::InvalidArgumentError(
        absl::StrCat("checkpoint format is \"", stored_format, "\", expected \"",
                     std::string(format), "\""));
  }
  SPRUNG_RETURN_IF_ERROR(CheckSameOptions(options, state.at("options")));
  SPRUNG_RETURN_IF_ERROR(CheckSameOptions(ProblemToJson(problem), state.at("problem")));
  return Random::StateFromHex(state.at("rng").get<std::string>());
}

}  // namespace sprung::coordinator
