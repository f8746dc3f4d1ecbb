#include "coordinator/identification/io/resume_json.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/identification/io/json_reader.h"
#include "coordinator/identification/io/result_json.h"

namespace sprung::coordinator::identification {
namespace {

nlohmann::json ParametersJson(const std::vector<FitParameter>& parameters) {
  nlohmann::json out = nlohmann::json::array();
  for (const FitParameter& p : parameters) {
    out.push_back({{"name", p.name},
                   {"targets", p.targets},
                   {"lower", JsonNumber(p.lower)},
                   {"upper", JsonNumber(p.upper)},
                   {"initial", JsonNumber(p.initial)}});
  }
  return out;
}

// {"step": the step as the result writes it, "parameters": its model's fit parameters}.
nlohmann::json StepModelJson(const Step& step, const ModelUnderTest& model) {
  return {{"step", StepToJson(step, /*with_series=*/false)},
          {"parameters", ParametersJson(model.parameters)}};
}

nlohmann::json EffectJson(const Effect& e) {
  nlohmann::json free = nlohmann::json::array();
  for (const EffectRole& r : e.free) {
    free.push_back({{"role", r.role},
                    {"lower", JsonNumber(r.lower)},
                    {"upper", JsonNumber(r.upper)},
                    {"initial", JsonNumber(r.initial)},
                    {"strength", r.strength}});
  }
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& [role, value] : e.fixed) fixed[role] = JsonNumber(value);
  return {{"name", e.name},
          {"description", e.description},
          {"element_type", e.element_type},
          {"scaled", e.scaled},
          {"delay", e.delay},
          {"takes_over_damping", e.takes_over_damping},
          {"fixed", fixed},
          {"free", free}};
}

// The step and its model (the step's own "model" with these parameters); the parameters must
// be the ones the step reports, in its order.
void ReadStepModel(JsonReader& in, const nlohmann::json& j, const std::string& path, Step* step,
                   ModelUnderTest* model) {
  const nlohmann::json* s = in.Member(j, path, "step");
  if (s == nullptr) return;
  *step = StepFromJson(in, *s, absl::StrCat(path, ".step"));
  model->model = step->model;
  in.Array(j, path, "parameters", [&](const nlohmann::json& p, const std::string& at) {
    FitParameter fp;
    fp.name = in.String(p, at, "name");
    fp.targets = in.Strings(p, at, "targets");
    fp.lower = in.Double(p, at, "lower");
    fp.upper = in.Double(p, at, "upper");
    fp.initial = in.Double(p, at, "initial");
    model->parameters.push_back(std::move(fp));
  });
  if (!in.status().ok()) return;
  const std::vector<ParameterEstimate>& fitted = step->fit.parameters;
  bool same = fitted.size() == model->parameters.size();
  for (std::size_t i = 0; same && i < fitted.size(); ++i) {
    same = fitted[i].name == model->parameters[i].name;
  }
  if (!same) {
    in.Invalid(absl::StrCat(path, ".parameters"), "do not match the step's fitted parameters");
  }
}

}  // namespace

nlohmann::json ResumeToJson(const ResumePoint& p) {
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    steps.push_back(StepModelJson(p.steps[i], p.step_models[i]));
  }
  nlohmann::json current = StepModelJson(p.current, p.model);
  current["cost"] = p.cost;
  nlohmann::json applied = nlohmann::json::array();
  for (const Effect& e : p.applied) applied.push_back(EffectJson(e));
  return {{"steps", steps},
          {"current", current},
          {"applied", applied},
          {"removed", p.removed},
          {"adds", p.adds},
          {"evaluations", p.evaluations},
          {"initial_validation_error", JsonNumber(p.initial_validation_error)}};
}

absl::StatusOr<ResumePoint> ResumeFromJson(const nlohmann::json& j) {
  if (!j.is_object()) return absl::InvalidArgumentError("resume point: not an object");
  JsonReader in;
  ResumePoint p;
  in.Array(j, "", "steps", [&](const nlohmann::json& s, const std::string& at) {
    p.steps.emplace_back();
    p.step_models.emplace_back();
    ReadStepModel(in, s, at, &p.steps.back(), &p.step_models.back());
  });
  if (const nlohmann::json* current = in.Member(j, "", "current")) {
    ReadStepModel(in, *current, "current", &p.current, &p.model);
    p.cost = in.Double(*current, "current", "cost");
  }
  in.Array(j, "", "applied", [&](const nlohmann::json& e, const std::string& at) {
    Effect effect;
    effect.name = in.String(e, at, "name");
    effect.description = in.String(e, at, "description");
    effect.element_type = in.String(e, at, "element_type");
    effect.scaled = in.Bool(e, at, "scaled");
    effect.delay = in.Bool(e, at, "delay");
    effect.takes_over_damping = in.Bool(e, at, "takes_over_damping");
    for (const auto& [role, value] : in.NumberMap(e, at, "fixed")) effect.fixed[role] = value;
    in.Array(e, at, "free", [&](const nlohmann::json& r, const std::string& r_at) {
      effect.free.push_back({in.String(r, r_at, "role"), in.Double(r, r_at, "lower"),
                             in.Double(r, r_at, "upper"), in.Double(r, r_at, "initial"),
                             in.Bool(r, r_at, "strength")});
    });
    p.applied.push_back(std::move(effect));
  });
  p.removed = in.Strings(j, "", "removed");
  p.adds = in.Int(j, "", "adds");
  p.evaluations = in.Int(j, "", "evaluations");
  p.initial_validation_error = in.Double(j, "", "initial_validation_error");
  SPRUNG_RETURN_IF_ERROR(in.status());
  return p;
}

}  // namespace sprung::coordinator::identification
