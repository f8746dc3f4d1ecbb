#include "worker/sim/elements/element_registry.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/field_error.h"
#include "common/text/suggest.h"
#include "worker/sim/elements/air_spring_damper_types.h"
#include "worker/sim/elements/force_map.h"
#include "worker/sim/elements/identification_elements.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/elements/nonlinear_element_types.h"
#include "worker/sim/elements/travel_elements.h"

namespace sprung::sim {
namespace {

std::vector<ElementType> BuildTypes() {
  std::vector<ElementType> types;
  types.push_back(
      {{"linear_spring",
        "Linear spring F = k x (x: extension of the connection, F: tension).",
        // Negative stiffness is a real design element (quasi-zero-stiffness isolators); the
        // range admits it, and the solver reports the resulting instability as divergence.
        {{"k", "N/m", "stiffness", 10000.0, -1.0e8, 1.0e8}}},
       [](std::span<const double> v) { return std::make_unique<LinearSpring>(v[0]); }});
  types.push_back({{"linear_damper",
                    "Linear viscous damper F = c v (v: extension rate of the connection).",
                    {{"c", "N s/m", "damping coefficient", 1000.0, 0.0, 1.0e7}}},
                   [](std::span<const double> v) { return std::make_unique<LinearDamper>(v[0]); }});
  AppendAirSpringDamperTypes(&types);  // air spring-damper laws (docs/references.md, 002)
  AddNonlinearElementTypes(&types);    // top mount, friction, hysteresis (Kaldas et al., 000)
  AddIdentificationElementTypes(&types);  // terms of the identification effect library
  AddTravelElementTypes(&types);          // its stops, play, knee and gas spring
  AddForceMapType(&types);                // the residual's non-parametric force
  return types;
}

}  // namespace

const std::vector<ElementType>& ElementTypes() {
  static const std::vector<ElementType>* const types = new std::vector<ElementType>(BuildTypes());
  return *types;
}

const ElementType* FindElementType(std::string_view name) {
  for (const ElementType& type : ElementTypes()) {
    if (type.info.name == name) return &type;
  }
  return nullptr;
}

int RoleIndex(const ElementType& type, std::string_view role) {
  for (size_t i = 0; i < type.info.parameters.size(); ++i) {
    if (type.info.parameters[i].name == role) return static_cast<int>(i);
  }
  return -1;
}

std::string UnknownElementTypeMessage(std::string_view type) {
  std::vector<std::string> known;
  for (const ElementType& t : ElementTypes()) known.push_back(t.info.name);
  return text::UnknownNameMessage("element type", std::string(type), known);
}

std::string UnknownRoleMessage(const ElementType& type, std::string_view role) {
  std::vector<std::string> known;
  for (const ParameterInfo& p : type.info.parameters) known.push_back(p.name);
  return absl::StrCat("unknown role '", std::string(role), "' of element type ", type.info.name,
                      " ", text::KnownNamesHint(std::string(role), known));
}

absl::Status CheckParameterValue(const ParameterInfo& info, std::string_view display_name,
                                 double value) {
  if (!std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrCat("parameter ", std::string(display_name), " = ", value, " is not finite"));
  }
  if (value < info.min || value > info.max) {
    std::string unit = info.unit.empty() ? "" : absl::StrCat(" ", info.unit);
    return absl::InvalidArgumentError(absl::StrFormat("parameter %s = %g is outside [%g, %g]%s",
                                                      std::string(display_name), value, info.min,
                                                      info.max, unit));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<ForceElement>> MakeElement(const ElementSpec& spec,
                                                          std::string_view field) {
  const ElementType* type = FindElementType(spec.type);
  if (type == nullptr) {
    return FieldError(absl::StrCat(std::string(field), ".type"),
                      UnknownElementTypeMessage(spec.type));
  }
  std::vector<double> values;
  for (const ParameterInfo& p : type->info.parameters) values.push_back(p.default_value);
  for (const auto& [role, value] : spec.parameters) {
    int i = RoleIndex(*type, role);
    if (i < 0) {
      return FieldError(absl::StrCat(std::string(field), ".parameters.", role),
                        UnknownRoleMessage(*type, role));
    }
    absl::Status s =
        CheckParameterValue(type->info.parameters[i], absl::StrCat(spec.name, ".", role), value);
    if (!s.ok()) return FieldError(std::string(field), s.message());
    values[i] = value;
  }
  return type->make(values);
}

}  // namespace sprung::sim
