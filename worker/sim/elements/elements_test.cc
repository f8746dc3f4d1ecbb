#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "worker/sim/elements/connection.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"

namespace sprung::sim {
namespace {

TEST(LinearSpring, ForceIsStiffnessTimesDeflectionAndIgnoresRate) {
  LinearSpring spring(29300.0);
  EXPECT_DOUBLE_EQ(spring.Force(0.01, 5.0, nullptr), 293.0);
  EXPECT_DOUBLE_EQ(spring.Linearise().stiffness, 29300.0);
  EXPECT_DOUBLE_EQ(spring.Linearise().damping, 0.0);
}

TEST(LinearDamper, ForceIsDampingTimesRateAndIgnoresDeflection) {
  LinearDamper damper(3000.0);
  EXPECT_DOUBLE_EQ(damper.Force(1.0, -0.2, nullptr), -600.0);
  EXPECT_DOUBLE_EQ(damper.Linearise().damping, 3000.0);
  EXPECT_DOUBLE_EQ(damper.Linearise().stiffness, 0.0);
}

TEST(Connection, ParallelElementForcesAndLinearisationsAdd) {
  Connection c("suspension");
  c.Add(std::make_unique<LinearSpring>(1000.0));
  c.Add(std::make_unique<LinearSpring>(500.0));
  c.Add(std::make_unique<LinearDamper>(200.0));
  EXPECT_EQ(c.StateSize(), 0);
  EXPECT_DOUBLE_EQ(c.Force(0.1, 0.5, nullptr), 1500.0 * 0.1 + 200.0 * 0.5);
  EXPECT_DOUBLE_EQ(c.Linearise().stiffness, 1500.0);
  EXPECT_DOUBLE_EQ(c.Linearise().damping, 200.0);
}

// A stateful element to check the connection's state layout: its state is its own integral
// of v, and its force reads it.
class Integrating final : public ForceElement {
 public:
  int StateSize() const override { return 2; }
  void InitialState(double* s) const override { s[0] = 1.0, s[1] = 2.0; }
  double Force(double, double, const double* s) const override { return s[0] + 10.0 * s[1]; }
  void StateDerivative(double, double v, const double*, double* ds) const override {
    ds[0] = v;
    ds[1] = -v;
  }
  Linearisation Linearise() const override { return {}; }
};

TEST(Connection, StatefulElementsGetConsecutiveSlicesAfterMemorylessOnes) {
  Connection c("mount");
  c.Add(std::make_unique<LinearSpring>(1.0));
  c.Add(std::make_unique<Integrating>());
  c.Add(std::make_unique<Integrating>());
  ASSERT_EQ(c.StateSize(), 4);
  double s[4] = {0, 0, 0, 0};
  c.InitialState(s);
  EXPECT_EQ(s[2], 1.0);
  EXPECT_EQ(s[3], 2.0);
  s[2] = 3.0;  // second Integrating: force 3 + 20
  EXPECT_DOUBLE_EQ(c.Force(0.5, 0.0, s), 0.5 + 21.0 + 23.0);
  double ds[4] = {0, 0, 0, 0};
  c.StateDerivative(0.0, 7.0, s, ds);
  EXPECT_EQ(ds[0], 7.0);
  EXPECT_EQ(ds[1], -7.0);
  EXPECT_EQ(ds[2], 7.0);
  EXPECT_EQ(ds[3], -7.0);
}

TEST(ElementRegistry, ListsLinearSpringAndDamperWithUnitsDefaultsAndRanges) {
  const ElementType* spring = FindElementType("linear_spring");
  ASSERT_NE(spring, nullptr);
  ASSERT_EQ(spring->info.parameters.size(), 1u);
  EXPECT_EQ(spring->info.parameters[0].name, "k");
  EXPECT_EQ(spring->info.parameters[0].unit, "N/m");
  EXPECT_LT(spring->info.parameters[0].min, spring->info.parameters[0].max);
  const ElementType* damper = FindElementType("linear_damper");
  ASSERT_NE(damper, nullptr);
  EXPECT_EQ(damper->info.parameters[0].name, "c");
  EXPECT_EQ(damper->info.parameters[0].unit, "N s/m");
  EXPECT_EQ(damper->info.parameters[0].min, 0.0);
  EXPECT_EQ(FindElementType("no_such_element"), nullptr);
  // Other types follow (air spring-damper laws, friction, ...); the linear pair leads.
  ASSERT_GE(ElementTypes().size(), 2u);
  EXPECT_EQ(ElementTypes()[0].info.name, "linear_spring");
  EXPECT_EQ(ElementTypes()[1].info.name, "linear_damper");
}

TEST(ElementRegistry, MakeElementAppliesSpecValuesAndTypeDefaults) {
  absl::StatusOr<std::unique_ptr<ForceElement>> set =
      MakeElement({"linear_spring", "extra", {{"k", 1234.0}}}, "e");
  ASSERT_TRUE(set.ok()) << set.status();
  EXPECT_DOUBLE_EQ((*set)->Force(1.0, 0.0, nullptr), 1234.0);
  absl::StatusOr<std::unique_ptr<ForceElement>> unset =
      MakeElement({"linear_damper", "d", {}}, "e");
  ASSERT_TRUE(unset.ok()) << unset.status();
  EXPECT_DOUBLE_EQ((*unset)->Force(0.0, 1.0, nullptr),
                   FindElementType("linear_damper")->info.parameters[0].default_value);
}

TEST(ElementRegistry, MakeElementRefusesUnknownTypeRoleAndBadValuesNamingTheField) {
  auto bad_type = MakeElement({"lin_spring", "x", {}}, "model.connections[0].elements[1]");
  EXPECT_EQ(bad_type.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(bad_type.status().message())
                .rfind(absl::StrCat("model.connections[0].elements[1].type: unknown element "
                                    "type 'lin_spring' (did you mean 'linear_spring'? nearest of ",
                                    ElementTypes().size(), " known: linear_spring, "),
                       0),
            0u)
      << bad_type.status();
  auto bad_role = MakeElement({"linear_spring", "x", {{"kk", 1.0}}}, "f");
  EXPECT_EQ(bad_role.status().message(),
            "f.parameters.kk: unknown role 'kk' of element type linear_spring (did you mean 'k'? "
            "known: k)");
  auto negative = MakeElement({"linear_damper", "d", {{"c", -5.0}}}, "f");
  EXPECT_EQ(negative.status().message(), "f: parameter d.c = -5 is outside [0, 1e+07] N s/m");
  auto nan =
      MakeElement({"linear_spring", "s", {{"k", std::numeric_limits<double>::quiet_NaN()}}}, "f");
  EXPECT_EQ(nan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(nan.status().message().find("not finite"), std::string::npos);
}

TEST(ElementRegistry, UnknownTypeAndRoleMessagesSuggestTheNearestAndListTheKnown) {
  // More types than a message lists in full: the nearest eight, the nearest first, and the
  // count of all.
  const std::string type = UnknownElementTypeMessage("bump_stopp");
  EXPECT_EQ(type.rfind(absl::StrCat("unknown element type 'bump_stopp' (did you mean "
                                    "'bump_stop'? nearest of ",
                                    ElementTypes().size(), " known: bump_stop, "),
                       0),
            0u)
      << type;
  EXPECT_NE(type.find("rebound_stop"), std::string::npos) << type;
  // A case-only difference is always suggested; a name sharing nothing is not.
  EXPECT_NE(UnknownElementTypeMessage("Linear_Damper").find("did you mean 'linear_damper'?"),
            std::string::npos);
  EXPECT_EQ(UnknownElementTypeMessage("tricycle").find("did you mean"), std::string::npos);
  EXPECT_EQ(UnknownRoleMessage(*FindElementType("linear_damper"), "k"),
            "unknown role 'k' of element type linear_damper (known: c)");
}

TEST(CheckParameterValue, MessageNamesParameterValueRangeAndUnit) {
  ParameterInfo ms{"ms", "kg", "body", 395.0, 1.0, 100000.0};
  EXPECT_TRUE(CheckParameterValue(ms, "ms", 395.0).ok());
  EXPECT_TRUE(CheckParameterValue(ms, "ms", 1.0).ok());  // bounds are inclusive
  EXPECT_EQ(CheckParameterValue(ms, "ms", -1.0).message(),
            "parameter ms = -1 is outside [1, 100000] kg");
  EXPECT_EQ(CheckParameterValue(ms, "ms", std::numeric_limits<double>::infinity()).message(),
            "parameter ms = inf is not finite");
}

}  // namespace
}  // namespace sprung::sim
