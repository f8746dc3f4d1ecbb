#include "coordinator/algorithms/hypervolume.h"

#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

// (1,3), (2,2), (3,1) under (4,4): strips of 3 x 1, 2 x 1 and 1 x 1.
TEST(Hypervolume, OfAStaircaseIsTheSumOfItsStrips) {
  EXPECT_DOUBLE_EQ(Hypervolume2D({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(Hypervolume({{3, 1}, {1, 3}, {2, 2}}, {4, 4}).value(), 6.0);
}

TEST(Hypervolume, IgnoresDominatedRepeatedAndOutOfReferencePoints) {
  EXPECT_DOUBLE_EQ(Hypervolume2D({{1, 3}, {2, 2}, {3, 1}, {3, 3}, {2, 2}, {5, 0}, {0, 4}}, {4, 4}),
                   6.0);
  EXPECT_DOUBLE_EQ(Hypervolume2D({}, {4, 4}), 0.0);
}

// Two boxes 2x2x1 and 1x1x2 overlapping in a unit cube: 4 + 2 - 1.
TEST(Hypervolume, OfTwoOverlappingBoxesIn3DCountsTheOverlapOnce) {
  EXPECT_DOUBLE_EQ(Hypervolume({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}).value(), 5.0);
}

// Three boxes 1x2x2 (permuted): 3 * 4 - 3 * 2 + 1 by inclusion-exclusion.
TEST(Hypervolume, OfThreeAxisPointsIn3DFollowsInclusionExclusion) {
  EXPECT_DOUBLE_EQ(Hypervolume({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {2, 2, 2}).value(), 7.0);
  EXPECT_DOUBLE_EQ(Hypervolume({{1, 1, 1}}, {2, 2, 2}).value(), 1.0);
}

TEST(Hypervolume, In4DOfTwoBoxesIsTheirUnion) {
  EXPECT_DOUBLE_EQ(Hypervolume({{0, 0, 0, 0}}, {1, 2, 3, 4}).value(), 24.0);
  EXPECT_DOUBLE_EQ(Hypervolume({{0, 0, 0, 1}, {1, 1, 1, 0}}, {2, 2, 2, 2}).value(), 9.0);
}

// The linear front f2 = 1 - f1 sampled at 101 points approaches the triangle's complement.
TEST(Hypervolume, OfADenseLinearFrontApproachesTheExactArea) {
  std::vector<std::vector<double>> front;
  for (int i = 0; i <= 100; ++i) front.push_back({i / 100.0, 1.0 - i / 100.0});
  const double hv = Hypervolume2D(front, {1.0, 1.0});
  EXPECT_LT(hv, 0.5);
  EXPECT_NEAR(hv, 0.5 - 0.5 / 100.0, 1e-12);  // 100 triangles of 0.01 x 0.01 / 2 missing
}

TEST(Hypervolume, RefusesMismatchedOrNonFiniteInput) {
  EXPECT_EQ(Hypervolume({{1, 2, 3}}, {4, 4}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Hypervolume({{1, NAN}}, {4, 4}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Hypervolume({{1, 2}}, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Hypervolume({{1, 2}}, {INFINITY, 4}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sprung::coordinator
