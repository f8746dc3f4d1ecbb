#include "worker/sim/catalogue.h"

#include <set>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

const ModelInfo* Find(const std::string& name) {
  for (const ModelInfo& m : GetCatalogue().models) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

TEST(Catalogue, ListsEveryVehicleAndBenchmarkModel) {
  std::set<std::string> names;
  for (const ModelInfo& m : GetCatalogue().models) names.insert(m.name);
  for (const char* expected : {"quarter_car", "half_car", "zdt1", "zdt2", "zdt3", "zdt4", "zdt6",
                               "dtlz2", "rastrigin", "rosenbrock", "binh_korn"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected;
  }
  EXPECT_TRUE(Find("quarter_car")->dynamic);
  EXPECT_FALSE(Find("zdt1")->dynamic);
}

TEST(Catalogue, EveryParameterHasADescriptionADefaultInsideItsRangeAndVehicleOnesAUnit) {
  for (const ModelInfo& m : GetCatalogue().models) {
    EXPECT_FALSE(m.parameters.empty()) << m.name;
    EXPECT_FALSE(m.outputs.empty()) << m.name;
    for (const ParameterInfo& p : m.parameters) {
      EXPECT_LE(p.min, p.max) << m.name << "." << p.name;  // n of binh_korn is [2, 2]
      EXPECT_GE(p.default_value, p.min) << m.name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << m.name << "." << p.name;
      EXPECT_FALSE(p.description.empty()) << m.name << "." << p.name;
      if (m.dynamic) {
        EXPECT_FALSE(p.unit.empty()) << m.name << "." << p.name;
      }
    }
  }
}

TEST(Catalogue, QuarterCarListsSeed004DefaultsUnitsAndPositiveMassRanges) {
  const ModelInfo* qc = Find("quarter_car");
  ASSERT_NE(qc, nullptr);
  struct Expected {
    const char* name;
    const char* unit;
    double value;
  };
  const Expected expected[] = {{"ms", "kg", 395},     {"mu", "kg", 38},      {"ks", "N/m", 29300},
                               {"cs", "N s/m", 3000}, {"kt", "N/m", 290000}, {"ct", "N s/m", 3100}};
  ASSERT_EQ(qc->parameters.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(qc->parameters[i].name, expected[i].name);
    EXPECT_EQ(qc->parameters[i].unit, expected[i].unit);
    EXPECT_EQ(qc->parameters[i].default_value, expected[i].value);
  }
  EXPECT_GT(qc->parameters[0].min, 0.0);  // masses strictly positive
  EXPECT_GT(qc->parameters[1].min, 0.0);
  EXPECT_EQ(qc->input_channels, std::vector<std::string>{"road"});
  ASSERT_EQ(qc->connections.size(), 2u);
  EXPECT_EQ(qc->connections[0].name, "suspension");
  EXPECT_EQ(qc->connections[0].default_elements,
            (std::vector<std::string>{"spring:linear_spring", "damper:linear_damper"}));
  std::set<std::string> outputs;
  for (const OutputInfo& o : qc->outputs) outputs.insert(o.name);
  for (const char* o : {"body_disp", "body_vel", "body_acc", "wheel_disp", "wheel_acc",
                        "susp_travel", "tyre_deflection", "tyre_force", "road_disp"}) {
    EXPECT_EQ(outputs.count(o), 1u) << o;
  }
}

TEST(Catalogue, HalfCarListsSeed004ParametersAndFrontRearChannels) {
  const ModelInfo* hc = Find("half_car");
  ASSERT_NE(hc, nullptr);
  std::vector<std::string> names;
  for (const ParameterInfo& p : hc->parameters) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"m", "J", "k1", "k2", "c1", "c2", "l1", "l2"}));
  EXPECT_EQ(hc->parameters[0].default_value, 1580);
  EXPECT_EQ(hc->parameters[1].unit, "kg m^2");
  EXPECT_EQ(hc->parameters[7].default_value, 1.43);
  EXPECT_EQ(hc->input_channels, (std::vector<std::string>{"front", "rear"}));
}

TEST(Catalogue, Zdt1HasDimensionParameterThirtyVariablesInUnitIntervalAndTwoObjectives) {
  const ModelInfo* zdt1 = Find("zdt1");
  ASSERT_NE(zdt1, nullptr);
  ASSERT_EQ(zdt1->parameters.size(), 31u);
  EXPECT_EQ(zdt1->parameters[0].name, "n");
  EXPECT_EQ(zdt1->parameters[0].default_value, 30);
  EXPECT_EQ(zdt1->parameters[1].name, "x1");
  EXPECT_EQ(zdt1->parameters[1].min, 0.0);
  EXPECT_EQ(zdt1->parameters[1].max, 1.0);
  ASSERT_EQ(zdt1->outputs.size(), 2u);
  EXPECT_EQ(zdt1->outputs[0].name, "f1");
}

TEST(Catalogue, ListsElementExcitationAndMetricTypes) {
  const Catalogue& c = GetCatalogue();
  std::set<std::string> elements, excitations, metrics;
  for (const TypeInfo& t : c.element_types) elements.insert(t.name);
  for (const TypeInfo& t : c.excitation_types) excitations.insert(t.name);
  for (const TypeInfo& t : c.metric_kinds) metrics.insert(t.name);
  for (const char* e : {"linear_spring", "linear_damper", "polynomial_spring", "piecewise_spring",
                        "power_law_damper", "digressive_damper"}) {
    EXPECT_EQ(elements.count(e), 1u) << e;
  }
  for (const char* e : {"step", "bump", "sine", "iso8608", "series"}) {
    EXPECT_EQ(excitations.count(e), 1u) << e;
  }
  for (const char* m : {"rms", "max_abs", "peak_to_peak", "psd_band", "value"}) {
    EXPECT_EQ(metrics.count(m), 1u) << m;
  }
}

}  // namespace
}  // namespace sprung::sim
