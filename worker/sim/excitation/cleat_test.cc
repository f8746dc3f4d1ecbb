#include <cmath>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/excitation/excitation.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

ExcitationSpec Cleat(double h, double l, double d) {
  ExcitationSpec spec;
  spec.type = "cleat";
  spec.parameters = {{"height", h}, {"length", l}, {"distance", d}};
  return spec;
}

TEST(Cleat, ProfileIsTheClosedFormTriangleAtTheScenarioSpeedAndAxleDelay) {
  // Ref. 000: 30 mm high at 60 km/h; 0.4 m long, 2 m ahead; rear axle 2.5 m behind.
  const double h = 0.03, l = 0.4, d = 2.0, v = 60.0 / 3.6, offset = 2.5;
  absl::StatusOr<std::unique_ptr<Excitation>> e =
      MakeExcitation(Cleat(h, l, d), v, 1.0, offset, "scenarios[0].channels.rear");
  ASSERT_TRUE(e.ok()) << e.status();
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.25 * i / 2000.0;
    const double u = v * t - offset - d;
    const double z = (u > 0 && u < l) ? h * (1.0 - std::abs(2.0 * u / l - 1.0)) : 0.0;
    const double zdot = (u > 0 && u < l / 2)   ? 2 * h / l * v
                        : (u > l / 2 && u < l) ? -2 * h / l * v
                                               : 0;
    EXPECT_NEAR((*e)->Displacement(t), z, 1e-15) << t;
    EXPECT_NEAR((*e)->Velocity(t), zdot, 1e-12) << t;
  }
  // The apex: x = d + l / 2 at t = (offset + d + l / 2) / v.
  EXPECT_NEAR((*e)->Displacement((offset + d + l / 2) / v), h, 1e-12);
}

TEST(Cleat, DefaultsAreThirtyMillimetresHighAndFourHundredLong) {
  ExcitationSpec spec;
  spec.type = "cleat";
  absl::StatusOr<std::unique_ptr<Excitation>> e = MakeExcitation(spec, 10.0, 1.0, 0.0, "e");
  ASSERT_TRUE(e.ok()) << e.status();
  EXPECT_NEAR((*e)->Displacement((1.0 + 0.2) / 10.0), 0.03, 1e-12);  // apex at d + l/2 = 1.2 m
  EXPECT_EQ((*e)->Displacement((1.0 + 0.4001) / 10.0), 0.0);
}

TEST(Cleat, NeedsAPositiveSpeedAndAPositiveLengthNamingTheField) {
  absl::StatusOr<std::unique_ptr<Excitation>> still =
      MakeExcitation(Cleat(0.03, 0.4, 1.0), 0.0, 1.0, 0.0, "scenarios[1].excitation");
  EXPECT_EQ(still.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(still.status().message()),
              HasSubstr("scenarios[1].excitation: type 'cleat' is a road profile"));
  absl::StatusOr<std::unique_ptr<Excitation>> flat =
      MakeExcitation(Cleat(0.03, 0.0, 1.0), 10.0, 1.0, 0.0, "scenarios[1].excitation");
  EXPECT_EQ(flat.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(flat.status().message()),
              HasSubstr("scenarios[1].excitation.parameters.length"));
}

}  // namespace
}  // namespace sprung::sim
