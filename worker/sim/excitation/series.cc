// series: a measured displacement record, linearly interpolated, held at its first and last
// values outside its time range. Velocity is the slope of the segment containing t (at a
// sample the later segment's), 0 outside the range.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Series final : public Excitation {
 public:
  Series(std::vector<double> time, std::vector<double> values, double delay)
      : time_(std::move(time)), values_(std::move(values)), delay_(delay) {}

  double Displacement(double t) const override {
    const double s = t - delay_;
    if (s <= time_.front()) return values_.front();
    if (s >= time_.back()) return values_.back();
    const std::size_t i = Segment(s);
    const double a = (s - time_[i]) / (time_[i + 1] - time_[i]);
    return values_[i] + a * (values_[i + 1] - values_[i]);
  }
  double Velocity(double t) const override {
    const double s = t - delay_;
    if (s < time_.front() || s >= time_.back()) return 0.0;
    const std::size_t i = Segment(s);
    return (values_[i + 1] - values_[i]) / (time_[i + 1] - time_[i]);
  }

 private:
  // i with time_[i] <= s < time_[i + 1]. REQUIRES: time_.front() <= s < time_.back().
  std::size_t Segment(double s) const {
    const auto it = std::upper_bound(time_.begin(), time_.end(), s);
    return static_cast<std::size_t>(it - time_.begin()) - 1;
  }

  const std::vector<double> time_;    // s, strictly increasing
  const std::vector<double> values_;  // m
  const double delay_;
};

}  // namespace

TypeInfo SeriesType() {
  return {"series",
          "Measured displacement (time, values), linearly interpolated, held constant outside "
          "its range; delayed by axle_offset / speed when speed > 0; no parameters",
          {}};
}

Result MakeSeries(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_RETURN_IF_ERROR(Parameters::Parse(spec.parameters, {}, "series", context.field).status());
  const std::string time_field = absl::StrCat(context.field, ".time");
  const std::string values_field = absl::StrCat(context.field, ".values");
  if (spec.time.size() < 2) {
    return FieldError(time_field,
                      absl::StrCat("needs at least 2 samples (got ", spec.time.size(), ")"));
  }
  if (spec.values.size() != spec.time.size()) {
    return FieldError(values_field, absl::StrCat("has ", spec.values.size(),
                                                 " samples but time has ", spec.time.size()));
  }
  for (std::size_t i = 0; i < spec.time.size(); ++i) {
    if (!std::isfinite(spec.time[i])) {
      return FieldError(absl::StrCat(time_field, "[", i, "]"), "must be finite");
    }
    if (!std::isfinite(spec.values[i])) {
      return FieldError(absl::StrCat(values_field, "[", i, "]"), "must be finite");
    }
    if (i > 0 && !(spec.time[i] > spec.time[i - 1])) {
      return FieldError(absl::StrCat(time_field, "[", i, "]"),
                        "must be strictly greater than the previous sample");
    }
  }
  return std::make_unique<Series>(spec.time, spec.values, context.Delay());
}

}  // namespace sprung::sim::excitation_internal
