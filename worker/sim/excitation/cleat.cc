// cleat: the triangle cleat of Kaldas et al. (docs/references.md, 000) as a road profile,
//   z(x) = h (1 - |2 (x - d) / l - 1|)  for d < x < d + l, else 0,  x = speed t - axle_offset:
// a ramp up over l/2 to the height h and down again. Velocity is the profile's slope times the
// speed, +-2 h speed / l, analytic (0 at the apex, like the mean of the two slopes).
//
// The paper's printed dimensions lost their zeros: "3 mm" high reads as 30 mm, "4 mm" long as 40 mm
// or 400 mm. The default length is 0.4 m: Sprung's tyres are point contacts, and a point contact
// rolling over a 40 mm cleat at 60 km/h sees a 2.4 ms spike whose spectrum reaches far beyond the
// 80 Hz of the paper's cost terms, while a real tyre envelops a cleat that short over its contact
// patch (about 0.1 .. 0.2 m). The 400 mm reading is crossed in 24 ms, its spectrum's first zero is
// at 2 v / l = 83 Hz: it covers exactly the paper's 0 .. 80 Hz harshness bands. Set length 0.04 for
// the literal reading.
#include <cmath>

#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/road_feature.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Cleat final : public RoadFeature {
 public:
  using RoadFeature::RoadFeature;

  double Displacement(double t) const override {
    const double u = Along(t);
    if (!Inside(u)) return 0.0;
    return height_ * (1.0 - std::abs(2.0 * u / length_ - 1.0));
  }
  double Velocity(double t) const override {
    const double u = Along(t);
    if (!Inside(u)) return 0.0;
    const double slope = 2.0 * height_ / length_;
    const double half = 0.5 * length_;
    return u < half ? slope * speed_ : (u > half ? -slope * speed_ : 0.0);
  }
};

}  // namespace

TypeInfo CleatType() {
  return {"cleat",
          "Triangle cleat z = h (1 - |2 (x - d) / l - 1|) for d < x < d + l (ref. 000; road "
          "profile, needs speed > 0; x = speed t - axle_offset)",
          {Param("height", "m", "cleat height h (ref. 000: 30 mm; negative: a pothole)", 0.03,
                 -10.0, 10.0),
           Param("length", "m",
                 "cleat length l along the road (ref. 000 reads 0.04 or 0.4; see the docs)", 0.4,
                 1e-6, kNoLimit),
           Param("distance", "m", "distance d from the front axle's start to the cleat", 1.0, 0.0,
                 kNoLimit)}};
}

Result MakeCleat(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(Parameters p, Parameters::Parse(spec.parameters, CleatType().parameters,
                                                          "cleat", context.field));
  SPRUNG_RETURN_IF_ERROR(RequireRoadSpeed("cleat", context));
  return std::make_unique<Cleat>(p.Get("height"), p.Get("length"), p.Get("distance"), context);
}

}  // namespace sprung::sim::excitation_internal
