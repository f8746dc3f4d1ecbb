// series: a measured displacement record, linearly interpolated, held at its first and last
// values outside its time range. Velocity is the slope of the segment containing t (at a
// sample the later segment's; SampleBefore the earlier's), 0 outside the range. A time within
// 1e-9 of the mean sample interval of a sample is at that sample, so fixed steps that land
// on the samples see each segment's own slope whatever the rounding of their times.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Series final : public Excitation {
 public:
  Series(std::vector<double> time, std::vector<double> values, double delay)
      : time_(std::move(time)),
        values_(std::move(values)),
        delay_(delay),
        per_second_(static_cast<double>(time_.size() - 1) / (time_.back() - time_.front())) {}

  double Displacement(double t) const override {
    const double s = t - delay_;
    if (s <= time_.front()) return values_.front();
    if (s >= time_.back()) return values_.back();
    return Interpolate(s, Segment(s));
  }
  double Velocity(double t) const override {
    const double s = t - delay_;
    return Inside(s) ? RateAfter(s, Segment(s)) : RateOutside(s, false);
  }
  // One segment lookup for both, as the solver asks up to four times per step.
  void Sample(double t, double* displacement, double* velocity) const override {
    SampleSide(t - delay_, false, displacement, velocity);
  }
  bool RateJumps() const override { return true; }
  void SampleBefore(double t, double* displacement, double* velocity) const override {
    SampleSide(t - delay_, true, displacement, velocity);
  }

 private:
  double Interpolate(double s, std::size_t i) const {
    const double a = (s - time_[i]) / (time_[i + 1] - time_[i]);
    return values_[i] + a * (values_[i + 1] - values_[i]);
  }
  double Slope(std::size_t i) const {
    return (values_[i + 1] - values_[i]) / (time_[i + 1] - time_[i]);
  }
  // How close to a sample a time counts as on it: far below a sample interval, far above the
  // rounding of step times counted in integers (about 1e-16 of the time). Without it a step
  // ending 1 ulp before a sample took the wrong segment's slope into its next step, which
  // made RK4 first order on measured records.
  double Snap() const { return 1e-9 / per_second_; }

  // Strictly between the first and last samples, by more than Snap(): where Segment answers
  // and both sides' slopes come from the segments around s.
  bool Inside(double s) const {
    return s > time_.front() + Snap() && s < time_.back() - Snap();
  }
  // The slope after s (before = false) or before it, at most Snap() from an end or beyond.
  double RateOutside(double s, bool before) const {
    const std::size_t last = time_.size() - 2;
    if (!before) return s >= time_.front() && s < time_.back() - Snap() ? Slope(0) : 0.0;
    return s >= time_.back() - Snap() && s <= time_.back() + Snap() ? Slope(last) : 0.0;
  }
  // The slope after s in segment i: the segment starting at s at a sample.
  double RateAfter(double s, std::size_t i) const {
    return Slope(time_[i + 1] - s <= Snap() ? i + 1 : i);
  }
  // The slope before s in segment i: the segment ending at s at a sample.
  double RateBefore(double s, std::size_t i) const {
    return Slope(s - time_[i] <= Snap() ? i - 1 : i);
  }
  void SampleSide(double s, bool before, double* displacement, double* velocity) const {
    if (!Inside(s)) {
      *displacement = s <= time_.front()  ? values_.front()
                      : s >= time_.back() ? values_.back()
                                          : Interpolate(s, Segment(s));
      *velocity = RateOutside(s, before);
      return;
    }
    const std::size_t i = Segment(s);
    *displacement = Interpolate(s, i);
    *velocity = before ? RateBefore(s, i) : RateAfter(s, i);
  }

  // i with time_[i] <= s < time_[i + 1]. REQUIRES: time_.front() <= s < time_.back().
  // Guessed from the mean spacing and corrected against the times, so the answer is the
  // search's; a record sampled evenly (every measured one) needs no search at all.
  std::size_t Segment(double s) const {
    const std::size_t last = time_.size() - 2;
    const double guess = std::floor((s - time_.front()) * per_second_);
    std::size_t i =
        guess > 0.0 ? static_cast<std::size_t>(std::min(guess, static_cast<double>(last))) : 0;
    for (int walk = 0; walk < 4; ++walk) {
      if (time_[i] > s) {
        --i;
      } else if (time_[i + 1] <= s) {
        ++i;
      } else {
        return i;
      }
    }
    const auto it = std::upper_bound(time_.begin(), time_.end(), s);
    return static_cast<std::size_t>(it - time_.begin()) - 1;
  }

  const std::vector<double> time_;    // s, strictly increasing
  const std::vector<double> values_;  // m
  const double delay_;
  const double per_second_;           // segments per second of the record, on average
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
