#include "coordinator/algorithms/bayesian/hypervolume_improvement.h"

#include <cmath>
#include <vector>

#include "common/random.h"
#include "coordinator/algorithms/hypervolume.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using Points = std::vector<std::vector<double>>;

// The plain definition, through the project's hypervolume: HV(front + y) - HV(front), averaged
// over `samples` draws of y.
double MonteCarloByDefinition(const Points& front, const std::vector<double>& reference,
                              const std::vector<double>& mean, const std::vector<double>& sd,
                              int samples, uint64_t seed) {
  Random rng(seed);
  const double base = Hypervolume2D(front, reference);
  Points with = front;
  with.push_back({0.0, 0.0});
  double sum = 0.0;
  for (int s = 0; s < samples; ++s) {
    with.back() = {mean[0] + sd[0] * rng.Normal(), mean[1] + sd[1] * rng.Normal()};
    sum += Hypervolume2D(with, reference) - base;
  }
  return sum / samples;
}

const Points kFront{{0.1, 0.9}, {0.3, 0.5}, {0.5, 0.35}, {0.8, 0.1}, {0.6, 0.6}};  // last dominated
const std::vector<double> kReference{1.0, 1.0};

TEST(ExpectedHypervolumeImprovement2D, MatchesMonteCarloWithAMillionSamplesWithinOnePercent) {
  for (const auto& [mean, sd] : std::vector<std::pair<std::vector<double>, std::vector<double>>>{
           {{0.4, 0.4}, {0.1, 0.15}}, {{0.2, 0.3}, {0.3, 0.05}}}) {
    const double exact = ExpectedHypervolumeImprovement2D(kFront, kReference, mean, sd);
    const double mc = MonteCarloByDefinition(kFront, kReference, mean, sd, 1000000, 17);
    EXPECT_GT(exact, 0.0);
    EXPECT_NEAR(exact, mc, 0.01 * mc) << mean[0] << "," << mean[1];
  }
}

TEST(ExpectedHypervolumeImprovement2D, IsZeroWhenFarDominatedWithTinyVariance) {
  EXPECT_LT(ExpectedHypervolumeImprovement2D(kFront, kReference, {0.9, 0.9}, {1e-6, 1e-6}), 1e-300);
  EXPECT_EQ(ExpectedHypervolumeImprovement2D(kFront, kReference, {0.9, 0.9}, {0.0, 0.0}), 0.0);
}

TEST(ExpectedHypervolumeImprovement2D, WithoutUncertaintyIsTheExactImprovement) {
  const std::vector<double> y{0.2, 0.4};
  Points with = kFront;
  with.push_back(y);
  EXPECT_NEAR(ExpectedHypervolumeImprovement2D(kFront, kReference, y, {0.0, 0.0}),
              Hypervolume2D(with, kReference) - Hypervolume2D(kFront, kReference), 1e-15);
}

TEST(ExpectedHypervolumeImprovement2D, OfAnEmptyFrontIsTheProductOfExpectedShortfalls) {
  // E[(1 - Y)^+] for Y ~ N(1, 1) is phi(0) = 1 / sqrt(2 pi).
  EXPECT_NEAR(ExpectedHypervolumeImprovement2D({}, kReference, {1.0, 1.0}, {1.0, 1.0}),
              1.0 / (2.0 * M_PI), 1e-15);
}

TEST(HypervolumeImprovement, EqualsTheDifferenceOfHypervolumesInThreeDimensions) {
  const Points front{{0.1, 0.8, 0.5}, {0.5, 0.2, 0.6}, {0.7, 0.7, 0.1}, {0.4, 0.4, 0.4}};
  const std::vector<double> reference{1.0, 1.0, 1.0};
  Random rng(3);
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> y{rng.UniformReal(), rng.UniformReal(), rng.UniformReal()};
    Points with = front;
    with.push_back(y);
    EXPECT_NEAR(HypervolumeImprovement(front, reference, y),
                *Hypervolume(with, reference) - *Hypervolume(front, reference), 1e-14);
  }
}

TEST(MonteCarloHypervolumeImprovement, AgreesWithTheExact2DEhvi) {
  Random rng(9);
  Points normals(20000, std::vector<double>(2));
  for (std::vector<double>& e : normals) e = {rng.Normal(), rng.Normal()};
  const std::vector<double> mean{0.4, 0.4};
  const std::vector<double> sd{0.1, 0.15};
  const double exact = ExpectedHypervolumeImprovement2D(kFront, kReference, mean, sd);
  EXPECT_NEAR(MonteCarloHypervolumeImprovement(kFront, kReference, mean, sd, normals), exact,
              0.03 * exact);
}

}  // namespace
}  // namespace sprung::coordinator
