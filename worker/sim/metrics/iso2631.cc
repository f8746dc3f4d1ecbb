#include "worker/sim/metrics/iso2631.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ISO 2631-1:1997 Table A.2 (docs/references.md, "ISO 2631-1 frequency weighting"). Q5 and Q6 of Wd
// are irrelevant (no step factor); 1 is a placeholder.
constexpr WeightingParameters kWk{0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0};
constexpr WeightingParameters kWd{0.4, 100.0, 2.0, 2.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0};
constexpr WeightingParameters kWf{0.08, 0.63, kInf, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1.0};
// The additional weightings of the same table (docs/references.md lists only the principal ones).
// Wj's Q4 is irrelevant (no transition factor); 1 is a placeholder.
constexpr WeightingParameters kWc{0.4, 100.0, 8.0, 8.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0};
constexpr WeightingParameters kWe{0.4, 100.0, 1.0, 1.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0};
constexpr WeightingParameters kWj{0.4, 100.0, kInf, kInf, 1.0, 3.75, 0.91, 5.32, 0.91, 1.0};

// The one list of weightings: as ISO 2631-1 spells them, and as metric labels spell them.
struct NamedWeighting {
  std::string_view standard;
  std::string_view label;
  Weighting weighting;
};
constexpr NamedWeighting kNames[] = {
    {"Wk", "wk", Weighting::kWk}, {"Wd", "wd", Weighting::kWd}, {"Wf", "wf", Weighting::kWf},
    {"Wc", "wc", Weighting::kWc}, {"We", "we", Weighting::kWe}, {"Wj", "wj", Weighting::kWj},
    {"none", "none", Weighting::kNone},
};

using Complex = std::complex<double>;

}  // namespace

const WeightingParameters& ParametersOf(Weighting weighting) {
  switch (weighting) {
    case Weighting::kWk:
      return kWk;
    case Weighting::kWd:
      return kWd;
    case Weighting::kWf:
      return kWf;
    case Weighting::kWc:
      return kWc;
    case Weighting::kWe:
      return kWe;
    case Weighting::kWj:
      return kWj;
    case Weighting::kNone:
      break;
  }
  SPRUNG_CHECK(false && "ParametersOf(kNone)");
  return kWk;
}

absl::StatusOr<Weighting> ParseWeighting(std::string_view name) {
  // ISO 2631-1 writes Wk, Wd, ...; specs written before that spelt them wk, wd: both hold.
  for (const NamedWeighting& n : kNames) {
    if (absl::EqualsIgnoreCase(std::string(n.standard), std::string(name))) return n.weighting;
  }
  return absl::InvalidArgumentError(
      text::UnknownNameMessage("weighting", std::string(name), KnownWeightingNames()));
}

std::vector<std::string> KnownWeightingNames() {
  std::vector<std::string> names;
  for (const NamedWeighting& n : kNames) names.emplace_back(n.standard);
  return names;
}

std::string_view WeightingName(Weighting weighting) {
  for (const NamedWeighting& n : kNames) {
    if (n.weighting == weighting) return n.label;
  }
  return "none";
}

Complex WeightingResponse(Weighting weighting, double f) {
  if (weighting == Weighting::kNone) return 1.0;
  const WeightingParameters& p = ParametersOf(weighting);
  const double two_pi = 2.0 * std::numbers::pi;
  const Complex s(0.0, two_pi * f);
  const double w1 = two_pi * p.f1, w2 = two_pi * p.f2, w3 = two_pi * p.f3, w4 = two_pi * p.f4;
  const Complex hh = s * s / (s * s + std::numbers::sqrt2 * w1 * s + w1 * w1);
  const Complex hl = w2 * w2 / (s * s + std::numbers::sqrt2 * w2 * s + w2 * w2);
  // s / w3 is exactly 0 for w3 = inf, as the definition intends, and the whole factor is 1
  // for w4 = inf (Wj).
  const Complex ht = (1.0 + s / w3) / (1.0 + s / (p.q4 * w4) + s * s / (w4 * w4));
  Complex hs = 1.0;
  if (std::isfinite(p.f5)) {
    const double w5 = two_pi * p.f5, w6 = two_pi * p.f6;
    hs = (s * s + s * w5 / p.q5 + w5 * w5) / (s * s + s * w6 / p.q6 + w6 * w6);
  }
  return p.k * hh * hl * ht * hs;
}

double WeightingMagnitude(Weighting weighting, double f) {
  return std::abs(WeightingResponse(weighting, f));
}

std::vector<std::string> ComfortLabels(double v) {
  // ISO 2631-1:1997 Annex C.2.3 (docs/references.md).
  std::vector<std::string> labels;
  if (v < 0.315) labels.push_back("not uncomfortable");
  if (v >= 0.315 && v <= 0.63) labels.push_back("a little uncomfortable");
  if (v >= 0.5 && v <= 1.0) labels.push_back("fairly uncomfortable");
  if (v >= 0.8 && v <= 1.6) labels.push_back("uncomfortable");
  if (v >= 1.25 && v <= 2.5) labels.push_back("very uncomfortable");
  if (v > 2.0) labels.push_back("extremely uncomfortable");
  return labels;
}

}  // namespace sprung::sim
