// Excitations: the displacement (and its rate) imposed on one input channel of a model.
// Road profiles (bump, iso8608, sine with a wavelength) are functions of distance travelled and
// need a speed; the channel's axle offset (m behind the front axle) delays them by offset/speed.
// Temporal shapes (step, sine with a frequency, series) are delayed by offset/speed as well when
// the speed is positive. An Excitation is immutable after creation and thread-safe.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_EXCITATION_H_
#define SPRUNG_WORKER_SIM_EXCITATION_EXCITATION_H_

#include <memory>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

class Excitation {
 public:
  virtual ~Excitation() = default;
  // Displacement in m at time t (s). Defined for every t; zero (or the initial value) before
  // the excitation starts.
  virtual double Displacement(double t) const = 0;
  // Rate of Displacement in m/s (analytic where the shape has one).
  virtual double Velocity(double t) const = 0;
  // Both at once, as the solver asks for them; excitations that share work between the two
  // override it. Must equal Displacement(t) and Velocity(t) bit for bit.
  virtual void Sample(double t, double* displacement, double* velocity) const {
    *displacement = Displacement(t);
    *velocity = Velocity(t);
  }
  // True when the rate jumps at known times that fixed steps land on (a series' samples):
  // there a step ending at t must see the rate before t (SampleBefore), the next one the rate
  // after it (Sample). An RK4 step that took the later rate in its last stage was first
  // order in the step on a measured record.
  virtual bool RateJumps() const { return false; }
  // The left limits at t (the values as t is approached from below); equal to Sample where
  // the excitation is continuous with a continuous rate.
  virtual void SampleBefore(double t, double* displacement, double* velocity) const {
    Sample(t, displacement, velocity);
  }
};

// Creates the excitation of one channel. `field` prefixes error messages
// (e.g. "scenarios[0].excitation"). Errors are INVALID_ARGUMENT naming the parameter:
// unknown type or parameter, non-finite or out-of-range value, a road profile without a
// positive speed, series with non-increasing time or mismatched lengths.
// `duration` (s) bounds what a random road must synthesise.
absl::StatusOr<std::unique_ptr<Excitation>> MakeExcitation(const ExcitationSpec& spec,
                                                           double speed, double duration,
                                                           double axle_offset,
                                                           std::string_view field);

// Every excitation type with its parameters (for the catalogue).
std::vector<TypeInfo> ExcitationTypes();

// ISO 8608 geometric-mean Gd(n0) in m^3 for road classes "A".."H" (n0 = 0.1 cycles/m).
absl::StatusOr<double> Iso8608ClassGd(std::string_view road_class);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_EXCITATION_H_
