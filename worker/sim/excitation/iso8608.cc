// iso8608: a random road of ISO 8608 roughness as a road profile. The road depends only on the
// seed, the spectrum parameters and the distance the scenario covers (speed * duration), never
// on the channel: every axle of a scenario drives over the same road, the rear axle at
// x = speed t - axle_offset. Positions before the start (x < 0) wrap onto the road's periodic
// tail unless fade_in is set, in which case the road is flat before x = 0 and rises into full
// roughness over fade_in metres by a raised cosine (so a model starting at rest on flat ground
// sees no initial jump).
//
// Left and right wheel tracks: `track` = 0 (default) is the reference road above, `track` = 1
// the right-hand track of the same road (random_road.h, TrackCoherence): same PSD, coherent
// with the left track by gamma(n) = exp(-coherence_decay n track_width). A model's channels get
// their track through their per-channel excitation spec (scenario.channels), e.g. fl and rl
// with track 0, fr and rr with the same parameters and track 1.
#include <cmath>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/road_feature.h"
#include "worker/sim/excitation/random_road.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Iso8608Road final : public Excitation {
 public:
  Iso8608Road(RandomRoad road, double speed, double axle_offset, double fade_in)
      : road_(std::move(road)), speed_(speed), axle_offset_(axle_offset), fade_in_(fade_in) {}

  double Displacement(double t) const override {
    const double x = speed_ * t - axle_offset_;
    return Fade(x) * road_.Height(x);
  }
  double Velocity(double t) const override {
    const double x = speed_ * t - axle_offset_;
    return speed_ * (FadeSlope(x) * road_.Height(x) + Fade(x) * road_.Slope(x));
  }
  void Sample(double t, double* displacement, double* velocity) const override {
    const double x = speed_ * t - axle_offset_;
    double height, slope;
    road_.HeightAndSlope(x, &height, &slope);
    *displacement = Fade(x) * height;
    *velocity = speed_ * (FadeSlope(x) * height + Fade(x) * slope);
  }

 private:
  double Fade(double x) const {
    if (fade_in_ <= 0.0 || x >= fade_in_) return 1.0;
    if (x <= 0.0) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * x / fade_in_));
  }
  double FadeSlope(double x) const {
    if (fade_in_ <= 0.0 || x >= fade_in_ || x <= 0.0) return 0.0;
    const double k = std::numbers::pi / fade_in_;
    return 0.5 * k * std::sin(k * x);
  }

  const RandomRoad road_;
  const double speed_, axle_offset_, fade_in_;
};

}  // namespace

TypeInfo Iso8608Type() {
  return {
      "iso8608",
      "ISO 8608 random road Gd(n) = gd_n0 (n / 0.1)^-waviness on [n_min, n_max]; class "
      "from road_class A..H or parameters.gd_n0 (default class C); road profile, needs "
      "speed > 0; same seed, same road",
      {Param("gd_n0", "m^3",
             "Gd at n0 = 0.1 cycles/m; excludes road_class (class means A 16e-6 .. H "
             "262144e-6)",
             256e-6, 1e-12, 1.0),
       Param("waviness", "1", "spectral slope w (ISO 8608: 2)", 2.0, 0.5, 5.0),
       Param("n_min", "cycles/m", "lowest spatial frequency (ISO 8608 range 0.011)", 0.011, 1e-4,
             10.0),
       Param("n_max", "cycles/m", "highest spatial frequency (ISO 8608 range 2.83)", 2.83, 1e-3,
             20.0),
       Param("seed", "1", "integer seed of the random phases", 1.0, 0.0, 0x1.0p53),
       Param("fade_in", "m", "raised-cosine run-in from flat road at x = 0 (0: none)", 0.0, 0.0,
             kNoLimit),
       Param("track", "1",
             "0: left (reference) wheel track; 1: right track, coherent with the left one by "
             "gamma(n) = exp(-coherence_decay n track_width)",
             0.0, 0.0, 1.0),
       Param("track_width", "m", "distance between the wheel tracks (track = 1)", 1.5, 0.0, 100.0),
       Param("coherence_decay", "1", "a in gamma(n) = exp(-a n track_width) (track = 1)", 2.0, 0.0,
             1000.0)}};
}

Result MakeIso8608(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(Parameters p, Parameters::Parse(spec.parameters, Iso8608Type().parameters,
                                                          "iso8608", context.field));
  SPRUNG_RETURN_IF_ERROR(RequireRoadSpeed("iso8608", context));
  RoadSpectrum spectrum;
  spectrum.gd_n0 = p.Get("gd_n0");
  if (!spec.road_class.empty()) {
    if (p.Has("gd_n0")) {
      return FieldError(p.Path("gd_n0"), "set either road_class or gd_n0, not both");
    }
    absl::StatusOr<double> gd = Iso8608ClassGd(spec.road_class);
    if (!gd.ok()) {
      return FieldError(absl::StrCat(context.field, ".road_class"), gd.status().message());
    }
    spectrum.gd_n0 = *gd;
  }
  spectrum.waviness = p.Get("waviness");
  spectrum.n_min = p.Get("n_min");
  spectrum.n_max = p.Get("n_max");
  if (!(spectrum.n_min < spectrum.n_max)) {
    return FieldError(p.Path("n_max"), absl::StrCat("must exceed n_min (", spectrum.n_min,
                                                    " cycles/m), got ", spectrum.n_max));
  }
  const double seed = p.Get("seed");
  if (std::floor(seed) != seed) {
    return FieldError(p.Path("seed"), absl::StrCat("must be an integer (got ", seed, ")"));
  }
  spectrum.seed = static_cast<std::uint64_t>(seed);
  const double track = p.Get("track");
  if (track != 0.0 && track != 1.0) {
    return FieldError(p.Path("track"), absl::StrCat("must be 0 (left) or 1 (right), got ", track));
  }
  // track_width and coherence_decay are accepted on the left track too (and ignored there), so
  // both channels can carry the same parameters but for `track`.
  const TrackCoherence coherence{p.Get("track_width"), p.Get("coherence_decay")};
  absl::StatusOr<RandomRoad> road = RandomRoad::Synthesise(
      spectrum, context.speed * context.duration, track == 1.0 ? &coherence : nullptr);
  if (!road.ok()) return FieldError(context.field, road.status().message());
  return std::make_unique<Iso8608Road>(*std::move(road), context.speed, context.axle_offset,
                                       p.Get("fade_in"));
}

}  // namespace sprung::sim::excitation_internal
