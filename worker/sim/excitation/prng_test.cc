#include "worker/sim/excitation/prng.h"

#include <cstdint>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

TEST(SplitMix64, MatchesTheReferenceSequenceForSeedZero) {
  // First outputs of Vigna's splitmix64.c seeded with 0.
  SplitMix64 mix(0);
  EXPECT_EQ(mix.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(mix.Next(), 0x06c45d188009454fULL);
}

TEST(Xoshiro256StarStar, MatchesAnIndependentImplementationForSeed42) {
  // Values from a separate Python transcription of xoshiro256** seeded through SplitMix64:
  // pins the stream so a refactor cannot silently change every random road.
  Xoshiro256StarStar rng(42);
  EXPECT_EQ(rng.Next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.Next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.Next(), 0xae17533239e499a1ULL);
}

TEST(Xoshiro256StarStar, SameSeedGivesTheSameStreamAndDifferentSeedsDiffer) {
  Xoshiro256StarStar a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t va = a.Next();
    EXPECT_EQ(va, b.Next());
    differs |= va != c.Next();
  }
  EXPECT_TRUE(differs);
}

TEST(Xoshiro256StarStar, UniformStaysInTheHalfOpenUnitIntervalWithMeanOneHalf) {
  Xoshiro256StarStar rng(1);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Standard error of the mean is 1 / sqrt(12 n) ~ 0.0009.
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

}  // namespace
}  // namespace sprung::sim
