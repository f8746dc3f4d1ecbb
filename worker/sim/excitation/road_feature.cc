#include "worker/sim/excitation/road_feature.h"

#include "absl/strings/str_cat.h"
#include "common/field_error.h"

namespace sprung::sim::excitation_internal {

absl::Status RequireRoadSpeed(const std::string& type, const Context& context) {
  if (context.speed > 0.0) return absl::OkStatus();
  return FieldError(context.field, absl::StrCat("type '", type,
                                                "' is a road profile and needs a positive "
                                                "scenario speed (got ",
                                                context.speed, " m/s)"));
}

}  // namespace sprung::sim::excitation_internal
