// Closed-form checks of the nonlinear elements that need no time integration. Driven (dynamic
// stiffness, loop) checks live in worker/sim/analysis/.
#include <cmath>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "worker/sim/elements/berg_friction.h"
#include "worker/sim/elements/bouc_wen.h"
#include "worker/sim/elements/bump_stop.h"
#include "worker/sim/elements/damper_law.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/maxwell.h"
#include "worker/sim/elements/series_damper_mount.h"
#include "worker/sim/elements/smooth_coulomb.h"

namespace sprung::sim {
namespace {

TEST(SmoothCoulomb, ForceIsFcTimesTanhOfRateOverBandAndIgnoresDeflection) {
  SmoothCoulomb friction(100.0, 0.01);
  EXPECT_NEAR(friction.Force(0.3, 0.01, nullptr), 100.0 * std::tanh(1.0), 1e-12);
  EXPECT_NEAR(friction.Force(-1.0, -0.02, nullptr), -100.0 * std::tanh(2.0), 1e-12);
  EXPECT_EQ(friction.Force(5.0, 0.0, nullptr), 0.0);
  EXPECT_DOUBLE_EQ(friction.Linearise().damping, 100.0 / 0.01);
}

TEST(BergFriction, MonotoneLoadingFromRestFollowsFmaxXOverXfrPlusX) {
  const double fmax = 40.0, xfr = 2e-4;
  BergFriction berg(fmax, xfr);
  double s[3];
  berg.InitialState(s);
  for (int i = 1; i <= 50; ++i) {
    const double x = 2e-5 * i;
    EXPECT_NEAR(berg.Force(x, 1.0, s), fmax * x / (xfr + x), 1e-12) << "x = " << x;
    berg.AfterStep(x, 1.0, s);  // still loading: the reference stays at rest
    EXPECT_EQ(s[0], 0.0);
    EXPECT_EQ(s[1], 0.0);
  }
  EXPECT_NEAR(berg.Force(xfr, 1.0, s), fmax / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(berg.Linearise().stiffness, fmax / xfr);
}

TEST(BergFriction, ReversalResetsReferenceToTurningPointAndUnloadingFollowsSecondBranch) {
  const double fmax = 40.0, xfr = 2e-4;
  BergFriction berg(fmax, xfr);
  double s[3];
  berg.InitialState(s);
  const double x1 = 3.0 * xfr;
  berg.AfterStep(0.5 * x1, 1.0, s);
  berg.AfterStep(x1, 1.0, s);
  const double f1 = fmax * x1 / (xfr + x1);  // 30 N
  berg.AfterStep(x1, -1.0, s);               // the reversal
  EXPECT_DOUBLE_EQ(s[0], x1);
  EXPECT_NEAR(s[1], f1, 1e-12);
  const double delta = f1 / fmax;
  for (double d : {1e-5, 1e-4, 5e-4, 2e-3}) {
    const double x = x1 - d;
    const double expected = f1 - d / (xfr * (1.0 + delta) + d) * (fmax + f1);
    EXPECT_NEAR(berg.Force(x, -1.0, s), expected, 1e-12) << "d = " << d;
  }
  // Pausing (v = 0) and moving on in the same direction is no reversal.
  berg.AfterStep(x1 - 1e-4, 0.0, s);
  berg.AfterStep(x1 - 2e-4, -1.0, s);
  EXPECT_DOUBLE_EQ(s[0], x1);
}

TEST(BergFriction, ForceStaysStrictlyInsideFfrMaxFarFromTheReference) {
  BergFriction berg(40.0, 2e-4);
  double s[3];
  berg.InitialState(s);
  EXPECT_LE(berg.Force(10.0, 1.0, s), 40.0);
  EXPECT_GE(berg.Force(-10.0, -1.0, s), -40.0);
  EXPECT_GT(berg.Force(10.0, 1.0, s), 39.99);
}

TEST(DamperLaw, VelocityInvertsForceForLinearAndAsymmetricPowerLaws) {
  for (const DamperLaw& law :
       {DamperLaw{1500.0, 0.0, 0.0, 1.0, 1.0}, DamperLaw{50.0, 2000.0, 0.3, 0.5, 1.0},
        DamperLaw{50.0, 2000.0, -0.4, 1.7, 2.0}, DamperLaw{1.0, 800.0, 0.0, 1.0, 0.5}}) {
    for (double v : {-1.7, -0.3, -1e-4, 0.0, 2e-6, 0.05, 0.8, 2.5}) {
      const double f = law.Force(v);
      EXPECT_NEAR(law.Velocity(f), v, 1e-12 * (1.0 + std::abs(v)))
          << "c " << law.c << " cp " << law.cp << " n " << law.n << " v " << v;
    }
  }
  DamperLaw asym{0.0, 1000.0, 0.5, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(asym.Force(0.2), 1000.0 * 1.5 * 0.2);    // rebound
  EXPECT_DOUBLE_EQ(asym.Force(-0.2), -1000.0 * 0.5 * 0.2);  // compression
}

TEST(Maxwell, ForceIsSpringOnInternalDisplacementAndRateIsKdOverC) {
  Maxwell m(2e5, DamperLaw{400.0, 0.0, 0.0, 1.0, 1.0});
  double s[1];
  m.InitialState(s);
  EXPECT_EQ(s[0], 0.0);
  s[0] = 1e-3;
  EXPECT_DOUBLE_EQ(m.Force(3e-3, 0.0, s), 2e5 * 2e-3);
  double ds[1];
  m.StateDerivative(3e-3, 0.0, s, ds);
  EXPECT_DOUBLE_EQ(ds[0], 2e5 * 2e-3 / 400.0);  // c xc' = kd (x - xc)
  EXPECT_DOUBLE_EQ(m.InternalRate(), 2e5 / 400.0);
  EXPECT_DOUBLE_EQ(m.Linearise().damping, 400.0);
}

TEST(BoucWen, StateRateIsAVAtZeroAndVanishesAtTheSaturatedHystereticDisplacement) {
  // n = 1, beta = gamma = 500 1/m: z_u = A / (beta + gamma) = 1 mm.
  BoucWen bw(1e5, 0.1, 1.0, 500.0, 500.0, 1.0);
  double s[1] = {0.0};
  double ds[1];
  bw.StateDerivative(0.0, 0.2, s, ds);
  EXPECT_DOUBLE_EQ(ds[0], 0.2);
  s[0] = 1e-3;
  bw.StateDerivative(0.0, 0.2, s, ds);
  EXPECT_NEAR(ds[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(bw.Force(2e-3, 0.0, s), 0.1 * 1e5 * 2e-3 + 0.9 * 1e5 * 1e-3);
}

TEST(BumpStop, ForceIsZeroInsideTheGapAndProgressiveBeyondIt) {
  BumpStop stop(0.03, 0.05, 2e6, 2.0);
  for (double x : {-0.03, -0.02, 0.0, 0.04, 0.05}) EXPECT_EQ(stop.Force(x, 1.0, nullptr), 0.0);
  EXPECT_NEAR(stop.Force(-0.04, 0.0, nullptr), -2e6 * 0.01 * 0.01, 1e-9);  // compression
  EXPECT_NEAR(stop.Force(0.07, 0.0, nullptr), 2e6 * 0.02 * 0.02, 1e-9);    // rebound
  EXPECT_EQ(stop.Linearise().stiffness, 0.0);
  EXPECT_DOUBLE_EQ(BumpStop(0.0, 0.0, 1e5, 1.0).Linearise().stiffness, 1e5);
}

TEST(SeriesDamperMount, NodeRateIsConnectionRateMinusDamperInverseOfMountForce) {
  TopMount mount;
  mount.ke1 = 5e5;
  mount.ke3 = 2e10;
  mount.friction = BergLaw{30.0, 2e-4};
  mount.kd = 2e5;
  mount.cd = 200.0;
  SeriesDamperMount strut(DamperLaw{1500.0, 0.0, 0.0, 1.0, 1.0}, mount);
  double s[SeriesDamperMount::kStateSize];
  strut.InitialState(s);
  s[SeriesDamperMount::kMountDeflection] = 1e-3;
  s[SeriesDamperMount::kMaxwell] = 4e-4;
  const double fm = 5e5 * 1e-3 + 2e10 * 1e-9 + 30.0 * 1e-3 / (2e-4 + 1e-3) + 2e5 * 6e-4;
  EXPECT_NEAR(strut.Force(0.0, 0.0, s), fm, 1e-9);
  double ds[SeriesDamperMount::kStateSize];
  strut.StateDerivative(0.0, 0.7, s, ds);
  EXPECT_NEAR(ds[SeriesDamperMount::kMountDeflection], 0.7 - fm / 1500.0, 1e-12);
  EXPECT_NEAR(ds[SeriesDamperMount::kMaxwell], 2e5 * 6e-4 / 200.0, 1e-12);
  EXPECT_EQ(strut.Linearise().stiffness, 0.0);
  EXPECT_DOUBLE_EQ(strut.Linearise().damping, 1500.0);
}

TEST(NonlinearElementRegistry, ListsEveryTypeWithUnitsDefaultsInsideRangesAndDescriptions) {
  const char* const names[] = {"smooth_coulomb", "berg_friction", "maxwell",
                               "bouc_wen",       "bump_stop",     "series_damper_mount"};
  for (const char* name : names) {
    const ElementType* type = FindElementType(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_FALSE(type->info.description.empty()) << name;
    for (const ParameterInfo& p : type->info.parameters) {
      EXPECT_FALSE(p.unit.empty()) << name << "." << p.name;
      EXPECT_FALSE(p.description.empty()) << name << "." << p.name;
      EXPECT_LT(p.min, p.max) << name << "." << p.name;
      EXPECT_GE(p.default_value, p.min) << name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << name << "." << p.name;
    }
    // Every type can be made from its defaults alone.
    absl::StatusOr<std::unique_ptr<ForceElement>> e = MakeElement({name, "e", {}}, "f");
    EXPECT_TRUE(e.ok()) << name << ": " << e.status();
  }
  const ElementType* berg = FindElementType("berg_friction");
  EXPECT_EQ(berg->info.parameters[0].name, "ffr_max");
  EXPECT_EQ(berg->info.parameters[0].unit, "N");
  EXPECT_EQ(berg->info.parameters[1].name, "x_fr");
  EXPECT_EQ(berg->info.parameters[1].unit, "m");
  const ElementType* strut = FindElementType("series_damper_mount");
  EXPECT_EQ(strut->info.parameters.size(), 12u);
  EXPECT_EQ(RoleIndex(*strut, "ke3"), 6);
  EXPECT_EQ(strut->info.parameters[6].unit, "N/m^3");
}

TEST(NonlinearElementRegistry, BadRolesAndValuesAreRejectedNamingTheField) {
  auto bad_role = MakeElement({"series_damper_mount", "strut", {{"ke4", 1.0}}},
                              "model.connections[1].elements[0]");
  EXPECT_EQ(bad_role.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(bad_role.status().message(),
            "model.connections[1].elements[0].parameters.ke4: unknown role 'ke4' of element "
            "type series_damper_mount (did you mean 'ke1'? known: c, cp, eta, n, ke1, ke2, ke3, "
            "ffr_max, x_fr, kd, cd, fd)");
  auto zero_band = MakeElement({"smooth_coulomb", "fr", {{"v_eps", 0.0}}}, "f");
  EXPECT_EQ(zero_band.status().message(), "f: parameter fr.v_eps = 0 is outside [1e-09, 10] m/s");
  auto eta = MakeElement({"maxwell", "mx", {{"eta", 1.0}}}, "f");
  EXPECT_EQ(eta.status().message(), "f: parameter mx.eta = 1 is outside [-0.95, 0.95] -");
  auto small_n = MakeElement({"bouc_wen", "bw", {{"n", 0.5}}}, "f");
  EXPECT_EQ(small_n.status().message(), "f: parameter bw.n = 0.5 is outside [1, 10] -");
}

}  // namespace
}  // namespace sprung::sim
