// The registry of force element types: what each type is called, its parameters (one per role,
// with unit, default and valid range) and how to make one. Used by the catalogue, by model
// building and by request validation. Immutable after first use; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_REGISTRY_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/elements/element.h"

namespace sprung::sim {

struct ElementType {
  TypeInfo info;  // info.parameters[i].name is role i
  // Makes an element from one value per role, in info.parameters order.
  // REQUIRES: values already checked with CheckParameterValue.
  std::function<std::unique_ptr<ForceElement>(std::span<const double> values)> make;
  // What ForceElement::Quantity(i, ...) returns, by index; every element also has its "force".
  std::vector<OutputInfo> quantities = {};
};

// Every registered type, in catalogue order.
const std::vector<ElementType>& ElementTypes();

// nullptr when `name` is not a registered type.
const ElementType* FindElementType(std::string_view name);

// Index of `role` in type.info.parameters, or -1.
int RoleIndex(const ElementType& type, std::string_view role);

// The messages for a type that FindElementType does not know and a role RoleIndex does not,
// with the nearest known name and the known names (common/text/suggest.h), e.g.
// "unknown element type 'bump_stopp' (did you mean 'bump_stop'? known: linear_spring, ...)" and
// "unknown role 'kk' of element type linear_spring (did you mean 'k'? known: k)".
std::string UnknownElementTypeMessage(std::string_view type);
std::string UnknownRoleMessage(const ElementType& type, std::string_view role);

// OK when `value` is finite and inside [info.min, info.max]; otherwise INVALID_ARGUMENT
// "parameter <display_name> = <value> is outside [min, max] <unit>" (or "... is not finite").
absl::Status CheckParameterValue(const ParameterInfo& info, std::string_view display_name,
                                 double value);

// Makes the element an ElementSpec describes; roles it leaves unset take the type's default.
// Errors are INVALID_ARGUMENT prefixed with `field` (e.g. "model.connections[0].elements[1]"):
// unknown type, unknown role, non-finite or out-of-range value.
absl::StatusOr<std::unique_ptr<ForceElement>> MakeElement(const ElementSpec& spec,
                                                          std::string_view field);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_REGISTRY_H_
