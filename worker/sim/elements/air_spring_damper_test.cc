// Closed-form checks of the ref. 002 air spring-damper laws and the digressive damper.
#include <cmath>
#include <memory>
#include <tuple>

#include "gtest/gtest.h"
#include "worker/sim/elements/air_spring_damper_types.h"
#include "worker/sim/elements/digressive_damper.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/piecewise_spring.h"
#include "worker/sim/elements/polynomial_spring.h"
#include "worker/sim/elements/power_law_damper.h"

namespace sprung::sim {
namespace {

using S = Seed002AirUnit;

// The seed's fits as printed, x in mm, v in mm/s, F in N.
double SeedFront(double x) { return 2.829 * x - 1.35 * x * x + 0.1267 * x * x * x; }
double SeedRear(double x) {
  const double k = 33.37, f0 = -108.4, a = -20, b = 20;
  if (x > b) return k * x - 80.75 * (x - b) * (x - b) + 15.43 * std::pow(x - b, 3) + f0;
  if (x < a) return k * x + 14.37 * (x - a) * (x - a) + 2.896 * std::pow(x - a, 3) + f0;
  return k * x + f0;
}
double SeedDamper(double c, double eta, double n, double v) {
  return c * (1.0 + eta * (v > 0 ? 1.0 : -1.0)) * std::pow(std::abs(v), n);
}

std::unique_ptr<ForceElement> MakeDefault(const char* type) {
  ElementSpec spec;
  spec.type = type;
  spec.name = "e";
  auto e = MakeElement(spec, "test");
  EXPECT_TRUE(e.ok()) << e.status();
  return std::move(e).value();
}

TEST(PolynomialSpring, DefaultsInMetresReproduceTheSeedFrontFitInMillimetres) {
  auto spring = MakeDefault("polynomial_spring");
  for (double mm : {-28.5, -20.0, -10.0, 0.0, 10.0, 22.0, 28.0}) {
    EXPECT_NEAR(spring->Force(mm * 1e-3, 0.0, nullptr), SeedFront(mm),
                1e-9 * (1.0 + std::abs(SeedFront(mm))))
        << mm << " mm";
  }
  EXPECT_DOUBLE_EQ(spring->Linearise().stiffness, 2829.0);
  EXPECT_DOUBLE_EQ(spring->Linearise().damping, 0.0);
}

TEST(PolynomialSpring,
     SeedFitGivesMinus4110NewtonsAtMinus28Point5MillimetresWithin4PercentOfTheBench) {
  // Bench table: (-28.5 mm, -4250 N). The fit's 28 mm value (1802 N) misses the bench's 2500 N
  // (the stop contact in the last 0.5 mm), so only the compression end is a check value.
  PolynomialSpring spring(S::kFrontK1, S::kFrontK2, S::kFrontK3);
  const double f = spring.Force(-0.0285, 0.0, nullptr);
  EXPECT_NEAR(f, -4110.16, 0.01);
  EXPECT_NEAR(f, -4250.0, 0.04 * 4250.0);
  EXPECT_NEAR(spring.Force(0.028, 0.0, nullptr), 1802.13, 0.01);
}

TEST(PiecewiseSpring, DefaultsReproduceTheSeedRearFitLessItsPreloadF0) {
  auto spring = MakeDefault("piecewise_spring");
  for (double mm : {-35.0, -30.0, -20.0, -10.0, 0.0, 15.0, 20.0, 25.0, 28.0}) {
    EXPECT_NEAR(spring->Force(mm * 1e-3, 0.0, nullptr), SeedRear(mm) + 108.4,
                1e-9 * (1.0 + std::abs(SeedRear(mm))))
        << mm << " mm";
  }
  EXPECT_DOUBLE_EQ(spring->Force(0.0, 0.0, nullptr), 0.0);  // static equilibrium at x = 0
  EXPECT_DOUBLE_EQ(spring->Linearise().stiffness, 33370.0);
}

TEST(PiecewiseSpring, ForceAndSlopeAreContinuousAtBothEndsOfTheLinearRange) {
  PiecewiseSpring spring(S::kRearK, S::kRearA, S::kRearB, S::kRearD, S::kRearE, S::kRearF,
                         S::kRearG);
  const double h = 1e-7;
  for (double end : {S::kRearA, S::kRearB}) {
    const double below = spring.Force(end - h, 0.0, nullptr);
    const double at = spring.Force(end, 0.0, nullptr);
    const double above = spring.Force(end + h, 0.0, nullptr);
    EXPECT_NEAR(at, S::kRearK * end, 1e-9);
    EXPECT_NEAR(below, at, 1.1 * S::kRearK * h);
    EXPECT_NEAR(above, at, 1.1 * S::kRearK * h);
    // One-sided slopes agree with k to O(h) (the added terms are quadratic in x - end).
    EXPECT_NEAR((above - at) / h, S::kRearK, 1e-2 * S::kRearK);
    EXPECT_NEAR((at - below) / h, S::kRearK, 1e-2 * S::kRearK);
  }
}

TEST(PiecewiseSpring, StiffensOutsideTheLinearRangeLikeTheSeedBenchEnds) {
  // Bench: (-35 mm, -8550 N), (28 mm, 3965 N); fit without F0: -7708.7 N and 3666.5 N.
  PiecewiseSpring spring(S::kRearK, S::kRearA, S::kRearB, S::kRearD, S::kRearE, S::kRearF,
                         S::kRearG);
  EXPECT_NEAR(spring.Force(-0.035, 0.0, nullptr), -7708.7, 0.1);
  EXPECT_NEAR(spring.Force(0.028, 0.0, nullptr), 3666.5, 0.1);
  EXPECT_NEAR(spring.Force(-0.035, 0.0, nullptr), -8550.0, 0.11 * 8550.0);
  EXPECT_NEAR(spring.Force(0.028, 0.0, nullptr), 3965.0, 0.08 * 3965.0);
}

TEST(PowerLawDamper, SiCoefficientsReproduceTheSeedFitsInMillimetresPerSecond) {
  struct Set {
    double c_mm, eta, n, c_si;
  };
  for (const Set& s : {Set{S::kFrontCmm, S::kFrontEta, S::kFrontN, S::FrontC()},
                       Set{S::kRearCmm, S::kRearEta, S::kRearN, S::RearC()}}) {
    PowerLawDamper damper(s.c_si, s.eta, s.n, S::kVEps);
    for (double mms : {-1000.0, -650.0, -130.0, -50.0, 50.0, 260.0, 650.0, 1000.0}) {
      const double expected = SeedDamper(s.c_mm, s.eta, s.n, mms);
      EXPECT_NEAR(damper.Force(0.0, mms * 1e-3, nullptr), expected, 1e-9 * std::abs(expected))
          << mms << " mm/s";
    }
  }
  // Front bench check value (650 mm/s, 4400 N): the fit gives 4597 N, within 5 %.
  PowerLawDamper front(S::FrontC(), S::kFrontEta, S::kFrontN, S::kVEps);
  EXPECT_NEAR(front.Force(0.0, 0.65, nullptr), 4400.0, 0.05 * 4400.0);
  EXPECT_NEAR(front.Force(0.0, -0.65, nullptr), -4600.0, 0.05 * 4600.0);
}

TEST(PowerLawDamper, SeedSetsDissipateInBothDirections) {
  for (auto [c, eta, n] : {std::tuple{S::FrontC(), S::kFrontEta, S::kFrontN},
                           std::tuple{S::RearC(), S::kRearEta, S::kRearN}}) {
    PowerLawDamper damper(c, eta, n, S::kVEps);
    for (double v = -2.0; v <= 2.0; v += 0.001) {
      if (v == 0.0) continue;
      EXPECT_GT(damper.Force(0.0, v, nullptr) * v, 0.0) << v;
    }
    EXPECT_GT(damper.Linearise().damping, 0.0);
  }
}

TEST(PowerLawDamper, IsZeroAtRestContinuousAtVEpsAndNoSteeperThanItsLinearRegionNearZero) {
  const double c = S::RearC(), eta = S::kRearEta, n = S::kRearN, eps = S::kVEps;
  PowerLawDamper damper(c, eta, n, eps);
  EXPECT_EQ(damper.Force(0.0, 0.0, nullptr), 0.0);
  const double slope_ext = c * (1 + eta) * std::pow(eps, n - 1);
  const double slope_comp = c * (eta - 1) * std::pow(eps, n - 1);
  EXPECT_NEAR(damper.Force(0.0, 1e-9, nullptr), slope_ext * 1e-9, 1e-15);
  EXPECT_NEAR(damper.Force(0.0, -1e-9, nullptr), -slope_comp * 1e-9, 1e-15);
  for (double sign : {1.0, -1.0}) {
    const double inside = damper.Force(0.0, sign * eps * (1 - 1e-9), nullptr);
    const double outside = damper.Force(0.0, sign * eps * (1 + 1e-9), nullptr);
    EXPECT_NEAR(inside, outside, 1e-6 * std::abs(outside));
  }
  EXPECT_DOUBLE_EQ(damper.Linearise().damping, 0.5 * (slope_ext + slope_comp));
  EXPECT_DOUBLE_EQ(damper.Linearise().stiffness, 0.0);
}

TEST(PowerLawDamper, RegistryRefusesSignsThatWouldFeedEnergyIn) {
  ElementSpec spec{"power_law_damper", "d", {{"c", 50.0}}};
  EXPECT_FALSE(MakeElement(spec, "f").ok());
  spec.parameters = {{"eta", -0.5}};
  EXPECT_FALSE(MakeElement(spec, "f").ok());
  spec.parameters = {{"c", S::RearC()}, {"eta", S::kRearEta}, {"n", S::kRearN}};
  EXPECT_TRUE(MakeElement(spec, "f").ok());
}

TEST(DigressiveDamper, FollowsTheLowSlopeToTheKneeAndTheHighSlopeBeyondInEachDirection) {
  DigressiveDamper d(2000.0, 800.0, 4000.0, 1500.0, 0.1);
  EXPECT_DOUBLE_EQ(d.Force(0.0, 0.05, nullptr), 200.0);
  EXPECT_DOUBLE_EQ(d.Force(0.0, 0.1, nullptr), 400.0);
  EXPECT_DOUBLE_EQ(d.Force(0.0, 0.3, nullptr), 400.0 + 1500.0 * 0.2);
  EXPECT_DOUBLE_EQ(d.Force(0.0, -0.05, nullptr), -100.0);
  EXPECT_DOUBLE_EQ(d.Force(0.0, -0.1, nullptr), -200.0);
  EXPECT_DOUBLE_EQ(d.Force(0.0, -0.3, nullptr), -200.0 - 800.0 * 0.2);
  EXPECT_DOUBLE_EQ(d.Linearise().damping, 3000.0);
}

TEST(DigressiveDamper, DefaultsMatchSeed002FrontBenchPointsAt130And650MillimetresPerSecond) {
  auto d = MakeDefault("digressive_damper");
  EXPECT_NEAR(d->Force(0.0, 0.13, nullptr), 1380.0, 10.0);
  EXPECT_NEAR(d->Force(0.0, 0.65, nullptr), 4400.0, 10.0);
  EXPECT_NEAR(d->Force(0.0, -0.13, nullptr), -1480.0, 10.0);
  EXPECT_NEAR(d->Force(0.0, -0.65, nullptr), -4600.0, 10.0);
}

TEST(AirSpringDamperTypes, AreRegisteredWithAUnitADescriptionAndADefaultInsideTheRangeOfEveryRole) {
  for (const char* name :
       {"polynomial_spring", "piecewise_spring", "power_law_damper", "digressive_damper"}) {
    const ElementType* type = FindElementType(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_FALSE(type->info.description.empty());
    for (const ParameterInfo& p : type->info.parameters) {
      EXPECT_FALSE(p.unit.empty()) << name << "." << p.name;
      EXPECT_FALSE(p.description.empty()) << name << "." << p.name;
      EXPECT_GE(p.default_value, p.min) << name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << name << "." << p.name;
    }
  }
  EXPECT_EQ(RoleIndex(*FindElementType("digressive_damper"), "v_knee"), 4);
  EXPECT_EQ(RoleIndex(*FindElementType("piecewise_spring"), "g"), 6);
}

}  // namespace
}  // namespace sprung::sim
