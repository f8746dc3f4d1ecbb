#include "worker/sim/metrics/iso2631.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

struct CheckValue {
  double f;
  double magnitude;
};

// ISO 2631-1 one-third-octave values (docs/references.md); the standard rounds them to 3 digits.
constexpr CheckValue kWk[] = {{1, 0.482},  {2, 0.531},  {4, 0.967},  {6.3, 1.054},
                              {10, 0.988}, {20, 0.636}, {40, 0.314}, {80, 0.132}};
constexpr CheckValue kWd[] = {{1, 1.011}, {2, 0.890}, {4, 0.512}, {10, 0.202}, {20, 0.100}};

double WorstRelativeDeviation(Weighting w, std::span<const CheckValue> table) {
  double worst = 0.0;
  for (const CheckValue& c : table) {
    const double rel = std::abs(WeightingMagnitude(w, c.f) / c.magnitude - 1.0);
    EXPECT_LT(rel, 0.01) << WeightingName(w) << " at " << c.f
                         << " Hz: " << WeightingMagnitude(w, c.f) << " vs " << c.magnitude;
    worst = std::max(worst, rel);
  }
  return worst;
}

TEST(Iso2631Weighting, WkMagnitudeMatchesTheStandardsThirdOctaveValuesWithinOnePercent) {
  // Measured: worst 0.28 % (at 80 Hz); Wd worst 0.15 % (at 20 Hz). The table has 3 digits.
  EXPECT_LT(WorstRelativeDeviation(Weighting::kWk, kWk), 0.01);
}

TEST(Iso2631Weighting, WdMagnitudeMatchesTheStandardsThirdOctaveValuesWithinOnePercent) {
  EXPECT_LT(WorstRelativeDeviation(Weighting::kWd, kWd), 0.01);
}

TEST(Iso2631Weighting, WfPeaksNearPointTwoHertzAndFallsAwayOnBothSides) {
  // Wf's passband is 0.1 .. 0.5 Hz (ISO 2631-1 Annex A); its gain there is close to 1.
  EXPECT_GT(WeightingMagnitude(Weighting::kWf, 0.16), 0.9);
  EXPECT_LT(WeightingMagnitude(Weighting::kWf, 0.02), 0.1);
  EXPECT_LT(WeightingMagnitude(Weighting::kWf, 4.0), 0.05);
}

TEST(Iso2631Weighting, NoneIsTheIdentity) {
  EXPECT_EQ(WeightingResponse(Weighting::kNone, 3.0), std::complex<double>(1.0, 0.0));
}

TEST(Iso2631Weighting, ParseAcceptsTheStandardsSpellingInAnyCaseAndNamesTheKnownOnesOtherwise) {
  EXPECT_EQ(*ParseWeighting("Wk"), Weighting::kWk);
  EXPECT_EQ(*ParseWeighting("wk"), Weighting::kWk);
  EXPECT_EQ(*ParseWeighting("WK"), Weighting::kWk);
  EXPECT_EQ(*ParseWeighting("Wd"), Weighting::kWd);
  EXPECT_EQ(*ParseWeighting("wf"), Weighting::kWf);
  EXPECT_EQ(*ParseWeighting("Wj"), Weighting::kWj);
  EXPECT_EQ(*ParseWeighting("None"), Weighting::kNone);
  absl::StatusOr<Weighting> bad = ParseWeighting("Wz");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(bad.status().message()),
            "unknown weighting 'Wz' (did you mean 'Wk'? known: Wk, Wd, Wf, Wc, We, Wj, none)");
  EXPECT_EQ(std::string(ParseWeighting("health").status().message()),
            "unknown weighting 'health' (known: Wk, Wd, Wf, Wc, We, Wj, none)");
}

TEST(ComfortLabels, ReturnEveryOverlappingBandThatHoldsTheValue) {
  EXPECT_THAT(ComfortLabels(0.2), ElementsAre("not uncomfortable"));
  EXPECT_THAT(ComfortLabels(0.315), ElementsAre("a little uncomfortable"));
  EXPECT_THAT(ComfortLabels(0.591), ElementsAre("a little uncomfortable", "fairly uncomfortable"));
  EXPECT_THAT(ComfortLabels(0.7), ElementsAre("fairly uncomfortable"));
  EXPECT_THAT(ComfortLabels(0.9), ElementsAre("fairly uncomfortable", "uncomfortable"));
  EXPECT_THAT(ComfortLabels(1.4), ElementsAre("uncomfortable", "very uncomfortable"));
  EXPECT_THAT(ComfortLabels(2.0), ElementsAre("very uncomfortable"));
  EXPECT_THAT(ComfortLabels(2.454), ElementsAre("very uncomfortable", "extremely uncomfortable"));
  EXPECT_THAT(ComfortLabels(3.0), ElementsAre("extremely uncomfortable"));
}

}  // namespace
}  // namespace sprung::sim
