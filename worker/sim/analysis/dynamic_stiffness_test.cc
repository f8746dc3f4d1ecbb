// Dynamic stiffness and driven-loop checks of the force elements against closed forms.
#include "worker/sim/analysis/dynamic_stiffness.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>

#include "gtest/gtest.h"
#include "worker/sim/analysis/harmonic_drive.h"
#include "worker/sim/elements/damper_law.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/elements/series_damper_mount.h"

namespace sprung::sim {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

DynamicStiffnessPoint At(const ElementSpec& spec, double amplitude, double f,
                         const HarmonicDriveOptions& options = {}) {
  absl::StatusOr<std::vector<DynamicStiffnessPoint>> p =
      DynamicStiffness(spec, amplitude, {f}, options);
  EXPECT_TRUE(p.ok()) << p.status();
  return p.ok() ? (*p)[0] : DynamicStiffnessPoint{};
}

// The linear series strut: damper c with a mount of ke1 only (no friction, no Maxwell).
ElementSpec LinearStrut(double c, double k) {
  return {"series_damper_mount",
          "strut",
          {{"c", c}, {"ke1", k}, {"ke2", 0.0}, {"ke3", 0.0}, {"ffr_max", 0.0}, {"kd", 0.0}}};
}

TEST(DynamicStiffness, LinearSpringIsItsStiffnessAtEveryFrequencyWithZeroLossAngle) {
  for (double f : {0.5, 5.0, 50.0, 500.0}) {
    DynamicStiffnessPoint p = At({"linear_spring", "s", {{"k", 32000.0}}}, 2e-3, f);
    EXPECT_NEAR(p.magnitude, 32000.0, 32000.0 * 1e-12) << f << " Hz";
    EXPECT_NEAR(p.loss_angle, 0.0, 1e-12) << f << " Hz";
    EXPECT_NEAR(p.energy_per_cycle, 0.0, 1e-12) << f << " Hz";
  }
}

TEST(DynamicStiffness, MaxwellMatchesAnalyticKdIwcOverKdPlusIwcWithinHalfPercent) {
  const double kd = 2e5, c = 300.0;
  double worst = 0.0;
  for (double f : {1.0, 10.0, 50.0, 106.0, 300.0, 1000.0}) {
    const double w = 2.0 * kPi * f;
    const Complex iwc(0.0, w * c);
    const Complex k = kd * iwc / (kd + iwc);
    DynamicStiffnessPoint p = At({"maxwell", "m", {{"kd", kd}, {"c", c}}}, 1e-3, f);
    const double err = std::abs(p.magnitude - std::abs(k)) / std::abs(k);
    worst = std::max(worst, err);
    EXPECT_LT(err, 5e-3) << f << " Hz";
    EXPECT_NEAR(p.loss_angle, std::arg(k), 5e-3) << f << " Hz";
  }
  std::printf("maxwell |K*| worst relative error %.3g\n", worst);
}

TEST(DynamicStiffness, SeriesLinearDamperAndMountEqualInverseSumOfInverseImpedances) {
  const double c = 1500.0, k = 5e5;
  double worst = 0.0;
  for (double f : {1.0, 10.0, 53.0, 100.0, 400.0}) {
    const Complex iwc(0.0, 2.0 * kPi * f * c);
    const Complex expected = 1.0 / (1.0 / iwc + 1.0 / k);
    DynamicStiffnessPoint p = At(LinearStrut(c, k), 1e-3, f);
    const Complex measured(p.storage, p.loss);
    const double err = std::abs(measured - expected) / std::abs(expected);
    worst = std::max(worst, err);
    EXPECT_LT(err, 5e-3) << f << " Hz";
  }
  std::printf("series damper + mount K* worst relative error %.3g\n", worst);
}

TEST(DynamicStiffness, SeriesDamperWithRigidMountIsTheLinearDamperAloneWithinPointOnePercent) {
  const double c = 1500.0;
  HarmonicDriveOptions options;
  options.transient_cycles = 2;  // the node's time constant c / k is 15 microseconds
  options.cycles = 2;
  options.steps_per_rate = 10;  // h * rate = 0.63: inside RK4's real-axis limit of 2.8
  for (double f : {2.0, 5.0}) {
    const double wc = 2.0 * kPi * f * c;
    // 1 / (1 / (i w c) + 1 / k) = i w c + (w c)^2 / k + ...: 5e-4 w c at 5 Hz.
    DynamicStiffnessPoint p = At(LinearStrut(c, 1e8), 1e-3, f, options);
    EXPECT_NEAR(p.loss, wc, 1e-3 * wc) << f << " Hz";
    EXPECT_NEAR(p.storage, 0.0, 1e-3 * wc) << f << " Hz";
  }
}

TEST(SeriesDamperMount,
     RigidMountForceFollowsTheProgressivePowerLawDamperAloneWithinPointTwoPercent) {
  // A progressive law (n > 1): its slope is finite at v = 0, so a 1e8 N/m mount is rigid against
  // it at every speed. (A digressive law, n < 1, has an infinite slope at v = 0, where any finite
  // mount takes over: there the series element rightly departs from the damper alone.)
  DamperLaw law{200.0, 1500.0, 0.2, 1.4, 1.0};
  TopMount rigid;
  rigid.ke1 = 1e8;
  rigid.friction = BergLaw{0.0, 1e-3};
  SeriesDamperMount strut(law, rigid);
  HarmonicDriveOptions options;
  options.transient_cycles = 2;  // the node's time constant is ~2 microseconds
  options.cycles = 2;
  options.steps_per_rate = 10;  // h * rate = 0.63: inside RK4's real-axis limit of 2.8
  double worst = 0.0, peak = 0.0;
  absl::Status s =
      DriveSine(strut, 2.5e-3, 20.0, options, [&](const DriveSample& d, bool analysed) {
        if (!analysed) return;
        worst = std::max(worst, std::abs(d.force - law.Force(d.v)));
        peak = std::max(peak, std::abs(d.force));
      });
  ASSERT_TRUE(s.ok()) << s;
  std::printf("rigid mount: worst |F - D(v)| %.3g N of peak %.4g N\n", worst, peak);
  EXPECT_LT(worst, 2e-3 * peak);
}

TEST(DynamicStiffness, PureCoulombDissipatesFourFcAPerCycleWithinOnePercent) {
  const double fc = 100.0, a = 1e-3;
  for (double f : {1.0, 5.0, 40.0}) {
    DynamicStiffnessPoint p = At({"smooth_coulomb", "fr", {{"force", fc}, {"v_eps", 1e-7}}}, a, f);
    EXPECT_NEAR(p.energy_per_cycle, 4.0 * fc * a, 0.01 * 4.0 * fc * a) << f << " Hz";
    // The first harmonic of a square wave of height Fc: K'' = 4 Fc / (pi A).
    EXPECT_NEAR(p.loss, 4.0 * fc / (kPi * a), 0.01 * 4.0 * fc / (kPi * a)) << f << " Hz";
  }
}

TEST(BergFriction, DrivenLoopStaysWithinFfrMaxAndDissipatesEnergy) {
  absl::StatusOr<std::unique_ptr<ForceElement>> berg =
      MakeElement({"berg_friction", "b", {{"ffr_max", 40.0}, {"x_fr", 2e-4}}}, "e");
  ASSERT_TRUE(berg.ok());
  double f_max = 0.0, f_min = 0.0;
  absl::Status s = DriveSine(**berg, 1e-3, 3.0, {}, [&](const DriveSample& d, bool) {
    f_max = std::max(f_max, d.force);
    f_min = std::min(f_min, d.force);
  });
  ASSERT_TRUE(s.ok());
  EXPECT_LT(f_max, 40.0);
  EXPECT_GT(f_min, -40.0);
  EXPECT_GT(f_max, 30.0);  // the loop is well developed at 5 x_fr
  DynamicStiffnessPoint p =
      At({"berg_friction", "b", {{"ffr_max", 40.0}, {"x_fr", 2e-4}}}, 1e-3, 3.0);
  EXPECT_GT(p.energy_per_cycle, 0.0);
  // Rate-independent: the loop, hence the loss stiffness, is the same at another frequency.
  DynamicStiffnessPoint q =
      At({"berg_friction", "b", {{"ffr_max", 40.0}, {"x_fr", 2e-4}}}, 1e-3, 30.0);
  EXPECT_NEAR(q.energy_per_cycle, p.energy_per_cycle, 1e-3 * p.energy_per_cycle);
  std::printf("berg loop: force in [%.4g, %.4g] N, %.4g J per cycle\n", f_min, f_max,
              p.energy_per_cycle);
}

TEST(BoucWen, DrivenLoopIsBoundedByElasticPlusSaturatedHystereticForceAndDissipative) {
  // k 1e5, alpha 0.1, A 1, beta = gamma = 500 1/m (z_u = 1 mm), driven at 3 mm.
  const ElementSpec spec{"bouc_wen", "bw", {{"k", 1e5}, {"alpha", 0.1}}};
  absl::StatusOr<std::unique_ptr<ForceElement>> bw = MakeElement(spec, "e");
  ASSERT_TRUE(bw.ok());
  const double bound = 0.1 * 1e5 * 3e-3 + 0.9 * 1e5 * 1e-3;
  double worst = 0.0;
  absl::Status s = DriveSine(**bw, 3e-3, 2.0, {}, [&](const DriveSample& d, bool) {
    worst = std::max(worst, std::abs(d.force));
  });
  ASSERT_TRUE(s.ok());
  EXPECT_LE(worst, bound * (1.0 + 1e-9));
  EXPECT_GT(worst, 0.9 * bound);
  DynamicStiffnessPoint p = At(spec, 3e-3, 2.0);
  EXPECT_GT(p.energy_per_cycle, 0.0);
  std::printf("bouc-wen: peak %.4g N (bound %.4g N), %.4g J per cycle\n", worst, bound,
              p.energy_per_cycle);
}

TEST(DynamicStiffness, NominalTopMountAloneStiffensWithFrequency) {
  // The mount alone: the strut with a damper far stiffer than the mount (c = 1e6 N s/m puts the
  // damper's own impedance above 6e6 N/m at 1 Hz; its share is then a fraction of a percent).
  const ElementSpec mount{"series_damper_mount", "m", {{"c", 1e6}}};
  double previous = 0.0;
  for (double f : {1.0, 10.0, 50.0, 100.0, 200.0}) {
    DynamicStiffnessPoint p = At(mount, 1e-4, f);
    std::printf("nominal mount at 0.1 mm, %5.0f Hz: %.1f N/mm, loss angle %.3f rad\n", f,
                p.magnitude / 1000.0, p.loss_angle);
    EXPECT_GT(p.magnitude, previous) << f << " Hz";
    previous = p.magnitude;
  }
}

TEST(DynamicStiffness, RefusesBadInputsNamingTheField) {
  EXPECT_EQ(DynamicStiffness({"linear_spring", "s", {}}, 0.0, {1.0}).status().message(),
            "amplitude: 0 m must be finite and > 0");
  EXPECT_EQ(DynamicStiffness({"linear_spring", "s", {}}, 1e-3, {1.0, -2.0}).status().message(),
            "frequencies_hz[1]: -2 Hz must be finite and > 0");
  EXPECT_EQ(std::string(DynamicStiffness({"spring", "s", {}}, 1e-3, {1.0}).status().message())
                .rfind("element.type: unknown element type 'spring' (nearest of ", 0),
            0u);
  HarmonicDriveOptions bad;
  bad.cycles = 0;
  EXPECT_EQ(DynamicStiffness({"linear_spring", "s", {}}, 1e-3, {1.0}, bad).status().message(),
            "options: cycles = 0 must be >= 1");
  HarmonicDriveOptions few;
  few.max_steps = 1e4;
  absl::StatusOr<std::vector<DynamicStiffnessPoint>> stiff =
      DynamicStiffness(LinearStrut(1.0, 1e10), 1e-3, {1.0}, few);
  EXPECT_EQ(stiff.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(stiff.status().message().rfind("frequencies_hz[0]: the drive at 1 Hz needs", 0), 0u)
      << stiff.status();
}

}  // namespace
}  // namespace sprung::sim
