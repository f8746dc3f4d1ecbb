#include "worker/sim/analysis/dynamic_stiffness.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {

absl::StatusOr<DynamicStiffnessPoint> DynamicStiffnessAt(const ForceElement& element,
                                                         double amplitude, double frequency_hz,
                                                         const HarmonicDriveOptions& options) {
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  // Uniform samples over whole periods: the rectangle rule is then an exact quadrature for the
  // trigonometric projections (up to the harmonic number of the step count).
  double sum_sin = 0.0, sum_cos = 0.0, sum = 0.0, work = 0.0;
  double count = 0.0, h = 0.0, last_t = 0.0;
  absl::Status s = DriveSine(element, amplitude, frequency_hz, options,
                             [&](const DriveSample& d, bool analysed) {
                               if (!analysed) {
                                 last_t = d.t;
                                 return;
                               }
                               h = d.t - last_t;
                               last_t = d.t;
                               sum_sin += d.force * std::sin(w * d.t);
                               sum_cos += d.force * std::cos(w * d.t);
                               sum += d.force;
                               work += d.force * d.v;
                               count += 1.0;
                             });
  if (!s.ok()) return s;
  DynamicStiffnessPoint p;
  p.frequency_hz = frequency_hz;
  p.storage = 2.0 * sum_sin / count / amplitude;
  p.loss = 2.0 * sum_cos / count / amplitude;
  p.magnitude = std::hypot(p.storage, p.loss);
  p.loss_angle = std::atan2(p.loss, p.storage);
  p.mean_force = sum / count;
  // integral F dx = integral F v dt, by the same periodic rectangle rule.
  p.energy_per_cycle = work * h / options.cycles;
  return p;
}

absl::StatusOr<std::vector<DynamicStiffnessPoint>> DynamicStiffness(
    const ElementSpec& element, double amplitude, const std::vector<double>& frequencies_hz,
    const HarmonicDriveOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("options: ", s.message()));
  }
  if (!(amplitude > 0.0) || !std::isfinite(amplitude)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("amplitude: %g m must be finite and > 0", amplitude));
  }
  for (size_t i = 0; i < frequencies_hz.size(); ++i) {
    const double f = frequencies_hz[i];
    if (!(f > 0.0) || !std::isfinite(f)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("frequencies_hz[%d]: %g Hz must be finite and > 0", i, f));
    }
  }
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<ForceElement> made, MakeElement(element, "element"));
  std::vector<DynamicStiffnessPoint> points;
  for (size_t i = 0; i < frequencies_hz.size(); ++i) {
    absl::StatusOr<DynamicStiffnessPoint> p =
        DynamicStiffnessAt(*made, amplitude, frequencies_hz[i], options);
    if (!p.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("frequencies_hz[", i, "]: ", p.status().message()));
    }
    points.push_back(*p);
  }
  return points;
}

}  // namespace sprung::sim
