// The sim library's definition reader: what it reads, and how it names what it refuses.
#include "worker/sim/models/definition_yaml.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

TEST(DefinitionYaml, ReadsEveryPartKeepingExpressionsAsWritten) {
  absl::StatusOr<ModelDefinition> d = ParseDefinitionYaml(R"(
name: rig
parameters: [{name: a, unit: m, default: 1.5, min: 0, max: 5}]
bodies:
  - {name: body, mass: 1200, dofs: [z, pitch], iyy: 2 * a, points: [{name: front, x: a}]}
inputs: [{name: road, offset: "a + 1", track: right}]
connections:
  - {name: spring, from: front, to: road, elements: [{name: k, type: linear_spring, parameters: {k: 2e4}}]}
outputs:
  - {name: sum, terms: [{connection: spring, quantity: force}, {input: road, quantity: displacement, scale: -1}]}
)",
                                                          "rig.yaml");
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->name, "rig");
  EXPECT_EQ(d->parameters[0].default_value, 1.5);
  EXPECT_EQ(d->bodies[0].mass, "1200");
  EXPECT_EQ(d->bodies[0].iyy, "2 * a");
  EXPECT_EQ(d->bodies[0].dofs, (std::vector<std::string>{"z", "pitch"}));
  EXPECT_EQ(d->bodies[0].points[0].x, "a");
  EXPECT_EQ(d->inputs[0].offset, "a + 1");
  EXPECT_EQ(d->connections[0].elements[0].parameters.at("k"), "2e4");
  ASSERT_EQ(d->outputs[0].terms.size(), 2u);
  EXPECT_EQ(d->outputs[0].terms[1].scale, -1.0);
}

TEST(DefinitionYaml, NamesAnUnknownFieldWithItsLineAndTheNearestName) {
  absl::StatusOr<ModelDefinition> d =
      ParseDefinitionYaml("name: rig\nbodies:\n  - {name: body, masss: 3}\n", "rig.yaml");
  ASSERT_FALSE(d.ok());
  EXPECT_THAT(std::string(d.status().message()),
              HasSubstr("rig.yaml:3:18: bodies[0]: unknown field 'masss' (did you mean 'mass'?"));
}

TEST(DefinitionYaml, RefusesMalformedShapesAndNumbers) {
  EXPECT_THAT(std::string(ParseDefinitionYaml("bodies: {name: x}\n", "f").status().message()),
              HasSubstr("bodies: expected a list"));
  EXPECT_THAT(std::string(ParseDefinitionYaml("parameters: [{name: a, default: high}]\n", "f")
                              .status()
                              .message()),
              HasSubstr("parameters[0].default: 'high' is not a finite number"));
  EXPECT_THAT(std::string(ParseDefinitionYaml("name: [a\n", "f").status().message()),
              HasSubstr("f:"));
  EXPECT_THAT(std::string(ParseDefinitionYaml("- 1\n", "f").status().message()),
              HasSubstr("expected a map"));
}

}  // namespace
}  // namespace sprung::sim
