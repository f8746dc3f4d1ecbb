#include "worker/sim/excitation/excitation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

constexpr char kField[] = "scenarios[0].excitation";

ExcitationSpec Spec(std::string type, std::map<std::string, double> parameters = {}) {
  ExcitationSpec spec;
  spec.type = std::move(type);
  spec.parameters = std::move(parameters);
  return spec;
}

std::unique_ptr<Excitation> Make(const ExcitationSpec& spec, double speed = 10.0,
                                 double offset = 0.0) {
  auto made = MakeExcitation(spec, speed, 5.0, offset, kField);
  EXPECT_TRUE(made.ok()) << made.status();
  return made.ok() ? *std::move(made) : nullptr;
}

// Expects INVALID_ARGUMENT whose message contains `path`.
void ExpectInvalid(const ExcitationSpec& spec, const std::string& path, double speed = 10.0) {
  auto made = MakeExcitation(spec, speed, 5.0, 0.0, kField);
  ASSERT_FALSE(made.ok()) << spec.type;
  EXPECT_EQ(made.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(made.status().message()), HasSubstr(path));
}

TEST(ExcitationTypes, ListsEveryTypeWithSaneParameterInfo) {
  std::set<std::string> names;
  for (const TypeInfo& t : ExcitationTypes()) {
    names.insert(t.name);
    EXPECT_FALSE(t.description.empty()) << t.name;
    for (const ParameterInfo& p : t.parameters) {
      EXPECT_FALSE(p.unit.empty()) << t.name << "." << p.name;
      EXPECT_LE(p.min, p.default_value) << t.name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << t.name << "." << p.name;
    }
  }
  EXPECT_EQ(names, (std::set<std::string>{"step", "bump", "sine", "iso8608", "series", "cleat",
                                          "white_noise"}));
}

TEST(MakeExcitation, UnknownTypeNamesTheTypeField) {
  ExpectInvalid(Spec("ramp"), "scenarios[0].excitation.type: unknown excitation type 'ramp'");
}

TEST(MakeExcitation, UnknownParameterIsRejectedByName) {
  ExpectInvalid(Spec("step", {{"hieght", 0.1}}), "scenarios[0].excitation.parameters.hieght");
}

TEST(MakeExcitation, UnknownTypeSuggestsTheNearestAndListsEveryType) {
  ExpectInvalid(Spec("iso8806"),
                "scenarios[0].excitation.type: unknown excitation type 'iso8806' (did you mean "
                "'iso8608'? known: step, bump, sine, iso8608, series, cleat, white_noise)");
  ExpectInvalid(Spec("ramp"),
                "scenarios[0].excitation.type: unknown excitation type 'ramp' (known: step, bump, "
                "sine, iso8608, series, cleat, white_noise)");
  ExpectInvalid(Spec("White_Noise"), "(did you mean 'white_noise'? known: ");
}

TEST(MakeExcitation, UnknownParameterSuggestsTheNearestOfTheType) {
  ExpectInvalid(Spec("step", {{"hieght", 0.1}}),
                "scenarios[0].excitation.parameters.hieght: unknown parameter for excitation type "
                "'step' (did you mean 'height'? known: ");
}

TEST(Iso8608ClassGd, AnUnknownClassListsTheClassesAndSuggestsTheCapital) {
  EXPECT_EQ(Iso8608ClassGd("c").status().message(),
            "unknown ISO 8608 road class 'c' (did you mean 'C'? known: A, B, C, D, E, F, G, H)");
  EXPECT_EQ(Iso8608ClassGd("I").status().message(),
            "unknown ISO 8608 road class 'I' (known: A, B, C, D, E, F, G, H)");
}

TEST(MakeExcitation, NonFiniteParameterSaysMustBeFinite) {
  ExpectInvalid(Spec("step", {{"height", std::nan("")}}),
                "scenarios[0].excitation.parameters.height: must be finite");
  ExpectInvalid(Spec("bump", {{"length", INFINITY}}),
                "scenarios[0].excitation.parameters.length: must be finite");
}

TEST(MakeExcitation, OutOfRangeParameterIsRejectedByName) {
  ExpectInvalid(Spec("bump", {{"length", 0.0}}), "scenarios[0].excitation.parameters.length");
  ExpectInvalid(Spec("step", {{"time", -1.0}}), "scenarios[0].excitation.parameters.time");
}

TEST(MakeExcitation, RoadProfilesNeedAPositiveSpeed) {
  ExpectInvalid(Spec("bump"), "positive scenario speed", 0.0);
  ExpectInvalid(Spec("iso8608"), "positive scenario speed", 0.0);
  ExpectInvalid(Spec("sine", {{"wavelength", 5.0}}),
                "scenarios[0].excitation.parameters.wavelength", 0.0);
}

TEST(MakeExcitation, FieldsOfAnotherTypeAreRejected) {
  ExcitationSpec spec = Spec("step");
  spec.road_class = "B";
  ExpectInvalid(spec, "scenarios[0].excitation.road_class");
  spec = Spec("bump");
  spec.time = {0.0, 1.0};
  ExpectInvalid(spec, "scenarios[0].excitation.time");
}

TEST(MakeExcitation, AMisspeltTypeIsNamedEvenWhenItCarriesAnotherTypesFields) {
  ExcitationSpec spec = Spec("iso8806");
  spec.road_class = "C";
  ExpectInvalid(spec, "scenarios[0].excitation.type: unknown excitation type 'iso8806'");
  spec = Spec("serie");
  spec.time = {0.0, 1.0};
  spec.values = {0.0, 0.0};
  ExpectInvalid(spec, "scenarios[0].excitation.type: unknown excitation type 'serie'");
}

TEST(MakeExcitation, NegativeSpeedIsRejected) {
  auto made = MakeExcitation(Spec("step"), -1.0, 1.0, 0.0, kField);
  EXPECT_EQ(made.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(Step, RisesToItsHeightAtItsTimeDelayedForTheRearAxle) {
  const auto front = Make(Spec("step", {{"height", 0.05}, {"time", 0.2}}));
  const auto rear = Make(Spec("step", {{"height", 0.05}, {"time", 0.2}}), 10.0, 2.5);
  EXPECT_EQ(front->Displacement(0.19), 0.0);
  EXPECT_EQ(front->Displacement(0.2), 0.05);
  EXPECT_EQ(rear->Displacement(0.44), 0.0);
  EXPECT_EQ(rear->Displacement(0.45), 0.05);
  EXPECT_EQ(front->Velocity(0.2), 0.0);
}

TEST(Step, AtRestEveryChannelStepsTogether) {
  const auto rear = Make(Spec("step", {{"time", 0.1}}), 0.0, 2.5);
  EXPECT_EQ(rear->Displacement(0.1), 0.05);  // default height
}

TEST(Bump, MatchesTheClosedFormOfSeed003) {
  const double h = 0.08, l = 0.6, d = 2.0, v = 3.0;
  const auto bump = Make(Spec("bump", {{"height", h}, {"length", l}, {"distance", d}}), v);
  for (double t = 0.0; t < 1.5; t += 0.01) {
    const bool on = t > d / v && t < (d + l) / v;
    const double arg = std::numbers::pi * v * (t - d / v) / l;
    EXPECT_NEAR(bump->Displacement(t), on ? h * std::sin(arg) : 0.0, 1e-15) << t;
    EXPECT_NEAR(bump->Velocity(t), on ? h * std::numbers::pi * v / l * std::cos(arg) : 0.0, 1e-12)
        << t;
  }
  EXPECT_NEAR(bump->Displacement((d + l / 2) / v), h, 1e-15);
}

TEST(Bump, RearAxleMeetsTheBumpOffsetOverSpeedLater) {
  const auto spec = Spec("bump", {{"distance", 1.0}});
  const auto front = Make(spec, 5.0);
  const auto rear = Make(spec, 5.0, 2.7);
  for (double t = 0.0; t < 1.0; t += 0.013) {
    EXPECT_NEAR(rear->Displacement(t + 2.7 / 5.0), front->Displacement(t), 1e-12);
  }
}

TEST(Sine, TemporalSineHasAnalyticVelocity) {
  const auto s = Make(Spec("sine", {{"amplitude", 0.02}, {"frequency", 1.5}, {"phase", 0.3}}));
  const double w = 2.0 * std::numbers::pi * 1.5;
  for (double t : {0.0, 0.1, 0.77}) {
    EXPECT_NEAR(s->Displacement(t), 0.02 * std::sin(w * t + 0.3), 1e-15);
    EXPECT_NEAR(s->Velocity(t), 0.02 * w * std::cos(w * t + 0.3), 1e-14);
  }
}

TEST(Sine, WavelengthGivesSpeedOverWavelengthAndDelaysTheRear) {
  // Ref. 004: 5 m wavelength at 50 km/h is 17.453 rad/s.
  const double v = 50.0 / 3.6;
  const auto front = Make(Spec("sine", {{"wavelength", 5.0}}), v);
  const auto rear = Make(Spec("sine", {{"wavelength", 5.0}}), v, 2.43);
  EXPECT_NEAR(front->Velocity(0.0) / 0.01, 17.453, 1e-3);
  EXPECT_NEAR(rear->Displacement(1.0 + 2.43 / v), front->Displacement(1.0), 1e-15);
}

TEST(Sine, FrequencyAndWavelengthTogetherAreRejected) {
  ExpectInvalid(Spec("sine", {{"frequency", 1.0}, {"wavelength", 5.0}}),
                "scenarios[0].excitation.parameters.wavelength: set either");
}

TEST(Series, InterpolatesLinearlyAndHoldsItsEnds) {
  ExcitationSpec spec = Spec("series");
  spec.time = {0.0, 1.0, 3.0};
  spec.values = {0.0, 0.1, -0.1};
  const auto s = Make(spec, 0.0);
  EXPECT_DOUBLE_EQ(s->Displacement(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(s->Displacement(0.5), 0.05);
  EXPECT_DOUBLE_EQ(s->Displacement(2.0), 0.0);
  EXPECT_DOUBLE_EQ(s->Displacement(9.0), -0.1);
  EXPECT_DOUBLE_EQ(s->Velocity(0.5), 0.1);
  EXPECT_DOUBLE_EQ(s->Velocity(2.0), -0.1);
  EXPECT_DOUBLE_EQ(s->Velocity(9.0), 0.0);
}

// The segment lookup guesses from the mean spacing; on an even record, an uneven one and at
// the samples themselves it must give the linear interpolation of the segment containing t
// (the later one at a sample; a wrong segment is off by far more than the tolerance), Sample
// must equal Displacement and Velocity bit for bit, and SampleBefore gives the earlier slope.
TEST(Series, SegmentLookupAgreesWithTheDefinitionOnEvenAndUnevenRecords) {
  for (const bool even : {true, false}) {
    ExcitationSpec spec = Spec("series");
    double t = 0.0;
    for (int k = 0; k < 2000; ++k) {
      spec.time.push_back(t);
      spec.values.push_back(std::sin(0.37 * k) + 0.01 * k);
      // Uneven: clustered samples and long gaps, so the guess is often far off.
      t += even ? 2e-3 : (k % 50 < 40 ? 1e-4 : 2e-2);
    }
    const auto s = Make(spec, 0.0);
    std::vector<double> probes = spec.time;  // exactly at every sample
    for (int k = 0; k < 5000; ++k) probes.push_back(-0.1 + (t + 0.2) * k / 4999.0);
    for (double p : probes) {
      SCOPED_TRACE(::testing::Message() << (even ? "even" : "uneven") << " t = " << p);
      const auto later = std::upper_bound(spec.time.begin(), spec.time.end(), p);
      double x = 0.0, v = 0.0;
      if (p <= spec.time.front()) {
        x = spec.values.front();
      } else if (p >= spec.time.back()) {
        x = spec.values.back();
      }
      if (p >= spec.time.front() && p < spec.time.back()) {
        const std::size_t i = static_cast<std::size_t>(later - spec.time.begin()) - 1;
        const double dt = spec.time[i + 1] - spec.time[i];
        v = (spec.values[i + 1] - spec.values[i]) / dt;
        if (p > spec.time.front()) {
          x = spec.values[i] + (p - spec.time[i]) / dt * (spec.values[i + 1] - spec.values[i]);
        }
      }
      // Against the formula written here: the last bit may differ (contraction into FMA).
      ASSERT_NEAR(s->Displacement(p), x, 1e-13);
      ASSERT_NEAR(s->Velocity(p), v, 1e-13 * std::max(1.0, std::abs(v)));
      double sx = 0.0, sv = 0.0;
      s->Sample(p, &sx, &sv);
      ASSERT_EQ(sx, s->Displacement(p));
      ASSERT_EQ(sv, s->Velocity(p));
    }
    // At a sample, and a rounding error either side of it: the later segment's slope after
    // it, the earlier one's before it (SampleBefore), the same displacement.
    for (std::size_t k = 1; k + 1 < spec.time.size(); k += 7) {
      const double at = spec.time[k];
      const double after = (spec.values[k + 1] - spec.values[k]) / (spec.time[k + 1] - at);
      const double before = (spec.values[k] - spec.values[k - 1]) / (at - spec.time[k - 1]);
      for (const double p : {at, std::nextafter(at, 0.0), std::nextafter(at, 1e9)}) {
        SCOPED_TRACE(::testing::Message() << "sample " << k << " t = " << p);
        double x = 0.0, v = 0.0, xb = 0.0, vb = 0.0;
        s->Sample(p, &x, &v);
        s->SampleBefore(p, &xb, &vb);
        ASSERT_NEAR(v, after, 1e-12 * std::max(1.0, std::abs(after)));
        ASSERT_NEAR(vb, before, 1e-12 * std::max(1.0, std::abs(before)));
        ASSERT_EQ(xb, x);
        ASSERT_NEAR(x, spec.values[k], 1e-14 * (1.0 + std::abs(before) + std::abs(after)));
      }
    }
    EXPECT_TRUE(s->RateJumps());
  }
}

TEST(Series, IsDelayedByOffsetOverSpeed) {
  ExcitationSpec spec = Spec("series");
  spec.time = {0.0, 1.0};
  spec.values = {0.0, 1.0};
  const auto rear = Make(spec, 10.0, 3.0);
  EXPECT_NEAR(rear->Displacement(0.8), 0.5, 1e-12);
}

TEST(Series, BadRecordsNameTheOffendingField) {
  ExcitationSpec spec = Spec("series");
  spec.time = {0.0};
  spec.values = {0.0};
  ExpectInvalid(spec, "scenarios[0].excitation.time: needs at least 2 samples");
  spec.time = {0.0, 1.0, 1.0};
  spec.values = {0.0, 1.0, 2.0};
  ExpectInvalid(spec, "scenarios[0].excitation.time[2]: must be strictly greater");
  spec.time = {0.0, 1.0};
  ExpectInvalid(spec, "scenarios[0].excitation.values: has 3 samples but time has 2");
  spec.values = {0.0, std::nan("")};
  ExpectInvalid(spec, "scenarios[0].excitation.values[1]: must be finite");
  spec.values = {0.0, 1.0};
  spec.parameters = {{"scale", 2.0}};
  ExpectInvalid(spec, "scenarios[0].excitation.parameters.scale");
}

}  // namespace
}  // namespace sprung::sim
