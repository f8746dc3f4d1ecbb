#include "worker/sim/excitation/excitation.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/text/suggest.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim {
namespace {

using excitation_internal::Context;

struct Kind {
  TypeInfo (*info)();
  excitation_internal::Result (*make)(const ExcitationSpec&, const Context&);
};

constexpr Kind kKinds[] = {
    {excitation_internal::StepType, excitation_internal::MakeStep},
    {excitation_internal::BumpType, excitation_internal::MakeBump},
    {excitation_internal::SineType, excitation_internal::MakeSine},
    {excitation_internal::Iso8608Type, excitation_internal::MakeIso8608},
    {excitation_internal::SeriesType, excitation_internal::MakeSeries},
    {excitation_internal::CleatType, excitation_internal::MakeCleat},
    {excitation_internal::WhiteNoiseType, excitation_internal::MakeWhiteNoise},
};

}  // namespace

absl::StatusOr<std::unique_ptr<Excitation>> MakeExcitation(const ExcitationSpec& spec, double speed,
                                                           double duration, double axle_offset,
                                                           std::string_view field_view) {
  // This Abseil's StrCat takes absl::string_view, which std::string_view does not convert to.
  const std::string field(field_view);
  // Scenario-level values are checked here once so no factory has to.
  if (!std::isfinite(speed) || speed < 0.0) {
    return FieldError(field,
                      absl::StrCat("scenario speed must be finite and >= 0 (got ", speed, ")"));
  }
  if (!std::isfinite(duration) || duration < 0.0) {
    return FieldError(
        field, absl::StrCat("scenario duration must be finite and >= 0 (got ", duration, ")"));
  }
  if (!std::isfinite(axle_offset)) {
    return FieldError(field, absl::StrCat("axle offset must be finite (got ", axle_offset, ")"));
  }
  // The type first: a misspelt type is named as such, not as its fields being misplaced.
  const Kind* found = nullptr;
  std::vector<std::string> known;
  for (const Kind& kind : kKinds) {
    if (kind.info().name == spec.type) found = &kind;
    known.push_back(kind.info().name);
  }
  if (found == nullptr) {
    return FieldError(absl::StrCat(field, ".type"),
                      text::UnknownNameMessage("excitation type", spec.type, known));
  }
  // Fields that belong to one type are errors elsewhere: they signal a mistaken type.
  if (!spec.road_class.empty() && spec.type != "iso8608") {
    return FieldError(absl::StrCat(field, ".road_class"), "applies only to type 'iso8608'");
  }
  if ((!spec.time.empty() || !spec.values.empty()) && spec.type != "series") {
    return FieldError(absl::StrCat(field, spec.time.empty() ? ".values" : ".time"),
                      "applies only to type 'series'");
  }
  return found->make(spec, Context{speed, duration, axle_offset, field});
}

std::vector<TypeInfo> ExcitationTypes() {
  std::vector<TypeInfo> out;
  for (const Kind& kind : kKinds) out.push_back(kind.info());
  return out;
}

absl::StatusOr<double> Iso8608ClassGd(std::string_view road_class) {
  // Geometric means of ISO 8608 classes, a factor 4 apart: A 16e-6 m^3 ... H 262144e-6 m^3.
  if (road_class.size() == 1 && road_class[0] >= 'A' && road_class[0] <= 'H') {
    return 16e-6 * std::pow(4.0, road_class[0] - 'A');
  }
  return absl::InvalidArgumentError(text::UnknownNameMessage(
      "ISO 8608 road class", std::string(road_class), {"A", "B", "C", "D", "E", "F", "G", "H"}));
}

}  // namespace sprung::sim
