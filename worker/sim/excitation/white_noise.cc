// white_noise: band-limited Gaussian white noise for FRF estimation (the white-noise runs of the
// multi-island GA cab suspension paper, docs/references.md, 002), a temporal shape delayed by
// axle_offset / speed like the others.
//
// Synthesised once per excitation as a periodic signal (periodic_signal.h) on a grid of
// 1 / (8 f_high) s, period P = the smallest power-of-two grid with P >= max(duration,
// 10 / f_low), at most 2^22 points. Every frequency k / P in [f_low, f_high] gets a complex
// Gaussian coefficient (independent real and imaginary N(0, 1), from Box-Muller on our own
// xoshiro256**, never a std:: distribution), so the signal is a Gaussian process with a flat
// expected PSD in the band and nothing outside it. `velocity` = 0 makes that spectrum the
// displacement's; `velocity` = 1 makes it the velocity's, and the displacement is its exact
// integral (coefficient / (i w); bounded because f_low > 0). The realisation is then scaled so
// that the flat quantity's RMS over one period is exactly `rms` (over a record shorter than P
// it is within sampling scatter of it). Same seed and settings, same signal on every machine.
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/random.h"
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/periodic_signal.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

constexpr int kMaxLog2Points = 22;

class WhiteNoise final : public Excitation {
 public:
  WhiteNoise(PeriodicSignal signal, double delay) : signal_(std::move(signal)), delay_(delay) {}
  double Displacement(double t) const override { return signal_.Value(t - delay_); }
  double Velocity(double t) const override { return signal_.Derivative(t - delay_); }

 private:
  const PeriodicSignal signal_;
  const double delay_;
};

}  // namespace

TypeInfo WhiteNoiseType() {
  return {"white_noise",
          "Band-limited Gaussian white noise on [f_low, f_high] of displacement (velocity = 0) or "
          "velocity (velocity = 1), RMS exactly `rms` over its period; temporal, delayed by "
          "axle_offset / speed; same seed, same signal",
          {Param("rms", "m or m/s", "RMS of the flat-spectrum quantity over one period", 0.001, 0.0,
                 10.0),
           Param("f_low", "Hz", "lowest frequency, > 0", 0.5, 1e-3, kNoLimit),
           Param("f_high", "Hz", "highest frequency, > f_low", 50.0, 1e-3, kNoLimit),
           Param("velocity", "1", "0: flat displacement PSD; 1: flat velocity PSD", 0.0, 0.0, 1.0),
           Param("seed", "1", "integer seed", 1.0, 0.0, 0x1.0p53)}};
}

Result MakeWhiteNoise(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(
      Parameters p, Parameters::Parse(spec.parameters, WhiteNoiseType().parameters, "white_noise",
                                      context.field));
  const double f_low = p.Get("f_low"), f_high = p.Get("f_high");
  if (!(f_low < f_high)) {
    return FieldError(p.Path("f_high"),
                      absl::StrCat("must exceed f_low (", f_low, " Hz), got ", f_high, " Hz"));
  }
  const double velocity = p.Get("velocity"), seed = p.Get("seed");
  if (velocity != 0.0 && velocity != 1.0) {
    return FieldError(p.Path("velocity"), absl::StrCat("must be 0 or 1 (got ", velocity, ")"));
  }
  if (std::floor(seed) != seed) {
    return FieldError(p.Path("seed"), absl::StrCat("must be an integer (got ", seed, ")"));
  }
  const double dt = 1.0 / (8.0 * f_high);
  const double length = std::max(context.duration, 10.0 / f_low);
  std::size_t m = 16;
  for (int log2 = 4; static_cast<double>(m) * dt < length; m *= 2) {
    if (++log2 > kMaxLog2Points) {
      return FieldError(context.field, absl::StrCat("white noise of ", length, " s at ", dt,
                                                    " s spacing needs "
                                                    "more than 2^",
                                                    kMaxLog2Points,
                                                    " points: shorten the "
                                                    "duration, raise f_low or lower f_high"));
    }
  }
  const double period = static_cast<double>(m) * dt;
  const double two_pi = 2.0 * std::numbers::pi;
  Random rng(static_cast<std::uint64_t>(seed));
  std::vector<std::complex<double>> c(m, 0.0);
  double mean_square = 0.0;  // of the flat quantity, sum |coefficient|^2 / 2
  for (std::size_t k = 1; k < m / 2; ++k) {
    const double f = static_cast<double>(k) / period;
    if (f < f_low || f > f_high) continue;
    // Box-Muller: 1 - u is in (0, 1], so the log is finite.
    const double r = std::sqrt(-2.0 * std::log(1.0 - rng.UniformReal()));
    const std::complex<double> g = std::polar(r, two_pi * rng.UniformReal());
    mean_square += 0.5 * std::norm(g);
    c[k] = velocity == 1.0 ? g / std::complex<double>(0.0, two_pi * f) : g;
  }
  if (mean_square > 0.0) {
    const double scale = p.Get("rms") / std::sqrt(mean_square);
    for (std::complex<double>& v : c) v *= scale;
  }
  return std::make_unique<WhiteNoise>(PeriodicSignal(dt, c), context.Delay());
}

}  // namespace sprung::sim::excitation_internal
