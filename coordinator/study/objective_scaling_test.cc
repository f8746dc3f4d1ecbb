#include "coordinator/study/objective_scaling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sprung::coordinator {
namespace {

std::vector<ObjectiveDef> FourKinds() {
  return {ObjectiveDef{"min"}, ObjectiveDef{"max", true}, ObjectiveDef{"norm", false, 1.0, true},
          ObjectiveDef{"max_norm", true, 1.0, true}};
}

TEST(ObjectiveScalingTest, NegatesMaximisedAndDividesNormalisedByTheNominalMagnitude) {
  const ObjectiveScaling s(FourKinds(), {7.0, 7.0, -4.0, 2.0});
  EXPECT_EQ(s.ToAlgorithm(0, 3.0), 3.0);
  EXPECT_EQ(s.ToAlgorithm(1, 3.0), -3.0);
  EXPECT_EQ(s.ToAlgorithm(2, 3.0), 0.75);  // |nominal| = 4
  EXPECT_EQ(s.ToAlgorithm(3, 3.0), -1.5);
}

// Nominal magnitudes are powers of two, so both directions are exact.
TEST(ObjectiveScalingTest, ToRawUndoesToAlgorithm) {
  const ObjectiveScaling s(FourKinds(), {7.0, 7.0, -4.0, 2.0});
  for (size_t i = 0; i < 4; ++i) {
    for (double raw : {-2.5, 0.0, 1.25, 96.0}) EXPECT_EQ(s.ToRaw(i, s.ToAlgorithm(i, raw)), raw);
  }
}

// A spread is the distance between two raw values, whatever the sense.
TEST(ObjectiveScalingTest, SpreadToRawIsTheRawDistanceOfAnAlgorithmSpaceSpread) {
  const ObjectiveScaling s(FourKinds(), {7.0, 7.0, -4.0, 2.0});
  for (size_t i = 0; i < 4; ++i) {
    const double centre = 0.375;
    const double spread = 0.25;
    EXPECT_EQ(s.SpreadToRaw(i, spread),
              std::fabs(s.ToRaw(i, centre + spread) - s.ToRaw(i, centre)));
  }
  EXPECT_EQ(s.SpreadToRaw(2, 0.25), 1.0);
}

TEST(ObjectiveScalingTest, MissingNominalValuesCountAsOne) {
  const ObjectiveScaling s(FourKinds(), {});
  EXPECT_EQ(s.ToAlgorithm(2, 3.0), 3.0);
  EXPECT_EQ(s.ToRaw(3, 3.0), -3.0);
}

}  // namespace
}  // namespace sprung::coordinator
