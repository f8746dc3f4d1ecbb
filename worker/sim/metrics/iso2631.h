// ISO 2631-1 frequency weightings in their analog definition (the principal Wk, Wd, Wf and the
// additional Wc, We, Wj), and the standard's comfort scale. Pure functions and constant data;
// thread-safe. The discrete filters that apply a weighting to a record are in
// weighting_filter.h.
//
// Each weighting is the product of four second-order factors (ISO 2631-1:1997, Annex A;
// s = j 2 pi f, w_i = 2 pi f_i; an infinite f_i removes the factor, or the numerator term):
//   high-pass   Hh = s^2 / (s^2 + sqrt(2) w1 s + w1^2)
//   low-pass    Hl = w2^2 / (s^2 + sqrt(2) w2 s + w2^2)
//   transition  Ht = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)
//   step        Hs = (s^2 + s w5 / Q5 + w5^2) / (s^2 + s w6 / Q6 + w6^2)
//   W = K Hh Hl Ht Hs
#ifndef SPRUNG_WORKER_SIM_METRICS_ISO2631_H_
#define SPRUNG_WORKER_SIM_METRICS_ISO2631_H_

#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::sim {

enum class Weighting {
  kNone,  // unweighted (identity): for tests and for signals weighted elsewhere
  kWk,    // vertical, z axis (seated, standing, recumbent)
  kWd,    // horizontal, x and y axes
  kWf,    // motion sickness, vertical
  kWc,    // seat-back, x axis
  kWe,    // rotational (roll, pitch, yaw) at the seat; input rad/s^2
  kWj,    // vertical at the head of a recumbent person
};

// The corner frequencies (Hz), quality factors and gain of one weighting. An infinite
// frequency drops its factor (Wd, Wc and We have no step; Wf's transition has no numerator
// zero; Wj has no transition at all, f3 = f4 = inf).
struct WeightingParameters {
  double f1, f2, f3, f4, q4, f5, q5, f6, q6, k;
};

// The table of ISO 2631-1 Annex A. REQUIRES: weighting != kNone.
const WeightingParameters& ParametersOf(Weighting weighting);

// "Wk", "Wd", "Wf", "Wc", "We", "Wj", "none", in any case ("wk" and "WK" too) -> Weighting;
// INVALID_ARGUMENT naming the known values (and the nearest, common/text/suggest.h) otherwise.
absl::StatusOr<Weighting> ParseWeighting(std::string_view name);
// The names ParseWeighting accepts, as ISO 2631-1 spells them ("Wk", ..., "none"), for help
// texts and errors.
std::vector<std::string> KnownWeightingNames();
// The lower-case name ("wk", ..., "none"): the spelling of stored metric labels.
std::string_view WeightingName(Weighting weighting);

// W(j 2 pi f) of the analog definition (identity for kNone). REQUIRES: f >= 0.
std::complex<double> WeightingResponse(Weighting weighting, double f);
// |W(j 2 pi f)|.
double WeightingMagnitude(Weighting weighting, double f);

// The labels of the ISO 2631-1 comfort scale (Annex C) that apply to a weighted acceleration
// (or total value) in m/s^2. The bands overlap by design, so a value can carry two labels:
//   < 0.315 "not uncomfortable", 0.315..0.63 "a little uncomfortable",
//   0.5..1 "fairly uncomfortable", 0.8..1.6 "uncomfortable", 1.25..2.5 "very uncomfortable",
//   > 2 "extremely uncomfortable".
// Closed bands include their edges ("a little" is 0.315 <= v <= 0.63); the open ends are strict
// (0.315 is not "not uncomfortable", 2 is not "extremely"). Labels come in the scale's order.
// REQUIRES: value finite and >= 0.
std::vector<std::string> ComfortLabels(double value);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_ISO2631_H_
