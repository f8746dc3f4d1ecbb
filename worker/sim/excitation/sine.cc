// sine: z = A sin(2 pi f (t - delay) + phase) for every t (a steady input, not switched on).
// With a wavelength it is the road profile z(x) = A sin(2 pi x / wavelength + phase), so
// f = speed / wavelength and the axle delay follows from x = speed t - axle_offset.
#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Sine final : public Excitation {
 public:
  Sine(double amplitude, double frequency, double phase, double delay)
      : amplitude_(amplitude),
        omega_(2.0 * std::numbers::pi * frequency),
        phase_(phase),
        delay_(delay) {}
  double Displacement(double t) const override {
    return amplitude_ * std::sin(omega_ * (t - delay_) + phase_);
  }
  double Velocity(double t) const override {
    return amplitude_ * omega_ * std::cos(omega_ * (t - delay_) + phase_);
  }

 private:
  const double amplitude_, omega_, phase_, delay_;
};

}  // namespace

TypeInfo SineType() {
  return {"sine",
          "Sinusoid A sin(2 pi f t + phase): set frequency (temporal) or wavelength (road "
          "profile, f = speed / wavelength, needs speed > 0); frequency 1 Hz if neither is set",
          {Param("amplitude", "m", "amplitude A", 0.01, -10.0, 10.0),
           Param("frequency", "Hz", "temporal frequency; excludes wavelength", 1.0, 1e-9, kNoLimit),
           Param("wavelength", "m", "road wavelength (ref. 004: 5 m); excludes frequency", 5.0,
                 1e-6, kNoLimit),
           Param("phase", "rad", "phase at t = delay", 0.0, -1e6, 1e6)}};
}

Result MakeSine(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(Parameters p, Parameters::Parse(spec.parameters, SineType().parameters,
                                                          "sine", context.field));
  double frequency = p.Get("frequency");
  if (p.Has("wavelength")) {
    if (p.Has("frequency")) {
      return FieldError(p.Path("wavelength"), "set either frequency or wavelength, not both");
    }
    if (!(context.speed > 0.0)) {
      return FieldError(p.Path("wavelength"),
                        absl::StrCat("a road wavelength needs a positive scenario speed (got ",
                                     context.speed, " m/s)"));
    }
    frequency = context.speed / p.Get("wavelength");
  }
  return std::make_unique<Sine>(p.Get("amplitude"), frequency, p.Get("phase"), context.Delay());
}

}  // namespace sprung::sim::excitation_internal
