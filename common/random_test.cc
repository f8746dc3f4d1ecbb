#include "common/random.h"

#include <vector>

#include "gtest/gtest.h"

namespace sprung {
namespace {

// SplitMix64 from 0 first yields 0xe220a8397b1dcdaf (Vigna's reference splitmix64.c).
TEST(Random, SeedsItsStateWithSplitMix64) {
  EXPECT_EQ(Random(0).state()[0], 0xe220a8397b1dcdafULL);
}

// The published xoshiro256** sequence from state {1, 2, 3, 4} (as in the rand_xoshiro crate's
// test vectors).
TEST(Random, MatchesTheReferenceXoshiro256StarStarSequence) {
  Random rng(0);
  rng.set_state({1, 2, 3, 4});
  EXPECT_EQ(rng.Next(), 11520u);
  EXPECT_EQ(rng.Next(), 0u);
  EXPECT_EQ(rng.Next(), 1509978240u);
  EXPECT_EQ(rng.Next(), 1215971899390074240u);
}

// Pinned so a change to the generator, the seeding or UniformReal, which would silently
// change every study's candidates, fails here first.
TEST(Random, StreamIsPinnedForSeed42) {
  Random rng(42);
  EXPECT_EQ(rng.Next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.Next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.Next(), 0xae17533239e499a1ULL);
  EXPECT_EQ(Random(42).UniformReal(), 0x1.5780b2e0c2ecp-4);
}

TEST(Random, UniformRealStaysInTheHalfOpenUnitInterval) {
  Random rng(1);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.UniformReal();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

// Counts over 7 values of 70,000 draws: each expects 10,000 with a standard deviation of
// about 93; 500 is over five deviations.
TEST(Random, UniformIntCoversItsRangeEvenly) {
  Random rng(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const uint64_t k = rng.UniformInt(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
  EXPECT_EQ(rng.UniformInt(1), 0u);
}

TEST(Random, NormalHasZeroMeanAndUnitVariance) {
  Random rng(4);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double z = rng.Normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / 100000, 0.0, 0.02);
  EXPECT_NEAR(sum_sq / 100000, 1.0, 0.02);
}

TEST(Random, StateRoundTripsThroughHexAndContinuesTheStream) {
  Random a(7);
  a.Next();
  Random b(0);
  b.set_state(Random::StateFromHex(a.StateToHex()).value());
  EXPECT_EQ(a.Next(), b.Next());
  EXPECT_FALSE(Random::StateFromHex("xyz").ok());
  EXPECT_FALSE(Random::StateFromHex(std::string(64, '0')).ok());
  EXPECT_FALSE(Random::StateFromHex(std::string(63, '0') + "g").ok());
}

TEST(Random, BernoulliAtZeroOrOneSpendsNoDraw) {
  Random a(8), b(8);
  EXPECT_FALSE(a.Bernoulli(0.0));
  EXPECT_TRUE(a.Bernoulli(1.0));
  EXPECT_EQ(a.Next(), b.Next());
}

TEST(Random, MatchesAnIndependentImplementationForSeed42) {
  // Values from a separate Python transcription of xoshiro256** seeded through SplitMix64:
  // pins the stream so a refactor cannot silently change every random road and every study.
  Random rng(42);
  EXPECT_EQ(rng.Next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.Next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.Next(), 0xae17533239e499a1ULL);
}

}  // namespace
}  // namespace sprung
