#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/metrics/welch.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

constexpr char kField[] = "scenarios[1].channels[rear]";

ExcitationSpec Road(double seed, std::string road_class = "C") {
  ExcitationSpec spec;
  spec.type = "iso8608";
  spec.road_class = std::move(road_class);
  spec.parameters["seed"] = seed;
  return spec;
}

std::unique_ptr<Excitation> Make(const ExcitationSpec& spec, double speed, double duration,
                                 double offset = 0.0) {
  auto made = MakeExcitation(spec, speed, duration, offset, kField);
  EXPECT_TRUE(made.ok()) << made.status();
  return made.ok() ? *std::move(made) : nullptr;
}

std::string ErrorOf(const ExcitationSpec& spec, double duration = 10.0) {
  auto made = MakeExcitation(spec, 20.0, duration, 0.0, kField);
  EXPECT_FALSE(made.ok());
  EXPECT_EQ(made.status().code(), absl::StatusCode::kInvalidArgument);
  return std::string(made.status().message());
}

TEST(Iso8608ClassGd, GivesTheGeometricMeansOfEveryClass) {
  const double expected[] = {16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6};
  for (int i = 0; i < 8; ++i) {
    const std::string road_class(1, static_cast<char>('A' + i));
    ASSERT_TRUE(Iso8608ClassGd(road_class).ok()) << road_class;
    EXPECT_DOUBLE_EQ(*Iso8608ClassGd(road_class), expected[i]) << road_class;
  }
  EXPECT_EQ(Iso8608ClassGd("I").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Iso8608ClassGd("c").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Iso8608ClassGd("").status().code(), absl::StatusCode::kInvalidArgument);
}

// Third-octave bands from 0.05 to 2 cycles/m: the measured band power, averaged over four
// seeds of a 20 km road (about 2000 degrees of freedom in the narrowest band, so a 10 %
// tolerance is more than four standard errors), must match the integral of Gd(n).
TEST(Iso8608, WelchPsdOfTheRoadMatchesGdWithinTenPercentFrom005To2CyclesPerMetre) {
  const double speed = 20.0, duration = 1000.0, dx = 0.05;
  const double gd_n0 = *Iso8608ClassGd("C"), n0 = 0.1;
  std::vector<double> edges;
  for (int k = 0; 0.05 * std::pow(2.0, k / 3.0) < 2.0; ++k) {
    edges.push_back(0.05 * std::pow(2.0, k / 3.0));
  }
  edges.push_back(2.0);
  std::vector<double> measured(edges.size() - 1, 0.0);
  const int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto road = Make(Road(seed), speed, duration);
    ASSERT_NE(road, nullptr);
    std::vector<double> z(static_cast<std::size_t>(speed * duration / dx));
    for (std::size_t i = 0; i < z.size(); ++i) {
      z[i] = road->Displacement(static_cast<double>(i) * dx / speed);
    }
    WelchOptions options;
    options.segment_length = 4096;  // 204.8 m: 0.0049 cycles/m resolution
    const Spectrum s = Welch(z, 1.0 / dx, options);
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
      measured[b] += BandIntegral(s, edges[b], edges[b + 1]) / kSeeds;
    }
  }
  double worst = 0.0;
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    // Integral of gd_n0 (n / n0)^-2 from a to b.
    const double expected = gd_n0 * n0 * n0 * (1.0 / edges[b] - 1.0 / edges[b + 1]);
    const double deviation = std::abs(measured[b] / expected - 1.0);
    worst = std::max(worst, deviation);
    EXPECT_LT(deviation, 0.10) << "band " << edges[b] << " .. " << edges[b + 1];
  }
  RecordProperty("worst_band_deviation_percent", std::to_string(100.0 * worst));
}

TEST(Iso8608, SameSeedGivesTheSameRoadAndADifferentSeedAnotherOne) {
  const auto a = Make(Road(7), 15.0, 20.0);
  const auto b = Make(Road(7), 15.0, 20.0);
  const auto c = Make(Road(8), 15.0, 20.0);
  double ab = 0.0, ac = 0.0, aa = 0.0, cc = 0.0;
  for (double t = 0.0; t < 20.0; t += 0.01) {
    EXPECT_EQ(a->Displacement(t), b->Displacement(t));
    EXPECT_EQ(a->Velocity(t), b->Velocity(t));
    ab += a->Displacement(t) - b->Displacement(t);
    ac += a->Displacement(t) * c->Displacement(t);
    aa += a->Displacement(t) * a->Displacement(t);
    cc += c->Displacement(t) * c->Displacement(t);
  }
  EXPECT_EQ(ab, 0.0);
  EXPECT_LT(std::abs(ac) / std::sqrt(aa * cc), 0.5);  // not the same road
}

TEST(Iso8608, RearChannelSeesTheFrontRoadOffsetOverSpeedLater) {
  const double speed = 12.0, wheelbase = 2.7;
  const auto front = Make(Road(3), speed, 30.0);
  const auto rear = Make(Road(3), speed, 30.0, wheelbase);
  for (double t = 0.0; t < 29.0; t += 0.0137) {
    EXPECT_NEAR(rear->Displacement(t + wheelbase / speed), front->Displacement(t), 1e-12);
    EXPECT_NEAR(rear->Velocity(t + wheelbase / speed), front->Velocity(t), 1e-9);
  }
}

TEST(Iso8608, ClassScalesTheSameRoadByTheSquareRootOfGd) {
  const auto c = Make(Road(5, "C"), 10.0, 10.0);
  const auto b = Make(Road(5, "B"), 10.0, 10.0);
  for (double t : {0.3, 1.7, 4.2, 9.9}) {
    EXPECT_NEAR(c->Displacement(t), 2.0 * b->Displacement(t), 1e-15);
  }
}

TEST(Iso8608, VelocityIsTheRateOfDisplacement) {
  const double speed = 25.0;
  const auto road = Make(Road(9), speed, 10.0);
  const double h = 1e-6;
  for (double t = 0.05; t < 10.0; t += 0.377) {
    const double rate = (road->Displacement(t + h) - road->Displacement(t - h)) / (2.0 * h);
    EXPECT_NEAR(road->Velocity(t), rate, 1e-5 * (1.0 + std::abs(rate))) << t;
  }
}

TEST(Iso8608, SampleGivesDisplacementAndVelocityBitForBit) {
  // The solver asks for both at once; the determinism contract needs the same numbers.
  ExcitationSpec faded = Road(5);
  faded.parameters["fade_in"] = 3.0;
  for (const auto& road : {Make(Road(9), 25.0, 10.0, 1.3), Make(faded, 12.0, 10.0, 2.5)}) {
    for (double t = -0.4; t < 10.0; t += 0.0137) {
      double u = 0.0, ud = 0.0;
      road->Sample(t, &u, &ud);
      ASSERT_EQ(u, road->Displacement(t)) << t;
      ASSERT_EQ(ud, road->Velocity(t)) << t;
    }
  }
}

TEST(Iso8608, FadeInStartsFlatAndReachesTheFullRoad) {
  ExcitationSpec faded = Road(4);
  faded.parameters["fade_in"] = 10.0;
  const auto full = Make(Road(4), 10.0, 10.0);
  const auto ramp = Make(faded, 10.0, 10.0, 2.0);
  const auto ramp_front = Make(faded, 10.0, 10.0);
  EXPECT_EQ(ramp->Displacement(0.1), 0.0);  // rear axle still before the road's start
  EXPECT_EQ(ramp->Velocity(0.1), 0.0);
  EXPECT_NEAR(ramp_front->Displacement(0.5), 0.5 * full->Displacement(0.5), 1e-15);
  EXPECT_EQ(ramp_front->Displacement(3.0), full->Displacement(3.0));
}

TEST(Iso8608, GdN0ParameterReplacesTheClass) {
  ExcitationSpec spec = Road(5, "");
  spec.parameters["gd_n0"] = 64e-6;
  const auto by_value = Make(spec, 10.0, 10.0);
  const auto by_class = Make(Road(5, "B"), 10.0, 10.0);
  EXPECT_EQ(by_value->Displacement(2.5), by_class->Displacement(2.5));
}

TEST(Iso8608, BadSettingsNameTheirField) {
  ExcitationSpec spec = Road(1, "Z");
  EXPECT_THAT(ErrorOf(spec), HasSubstr("scenarios[1].channels[rear].road_class"));
  spec = Road(1);
  spec.parameters["gd_n0"] = 1e-4;
  EXPECT_THAT(ErrorOf(spec), HasSubstr("parameters.gd_n0: set either road_class or gd_n0"));
  spec = Road(1.5);
  EXPECT_THAT(ErrorOf(spec), HasSubstr("parameters.seed: must be an integer"));
  spec = Road(1);
  spec.parameters["n_min"] = 1.0;
  spec.parameters["n_max"] = 0.5;
  EXPECT_THAT(ErrorOf(spec), HasSubstr("parameters.n_max: must exceed n_min"));
  spec = Road(1);
  spec.parameters["waviness"] = NAN;
  EXPECT_THAT(ErrorOf(spec), HasSubstr("parameters.waviness: must be finite"));
  // 20 m/s for 1e6 s needs a 20,000 km road.
  EXPECT_THAT(ErrorOf(Road(1), 1e6), HasSubstr("scenarios[1].channels[rear]: a random road"));
}

}  // namespace
}  // namespace sprung::sim
