// Model definitions: the refusals of bad definitions (each names its field), the small-angle
// kinematics of points, parameters addressed as documented, and the size a worker must take.
#include "worker/sim/models/defined_topology.h"

#include <algorithm>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/models/expression.h"

namespace sprung::sim {
namespace {

using ::testing::HasSubstr;

// A rigid body (heave, pitch, roll) on four corner springs to ground, plus a seat mass on the
// body: small, but it exercises every part of a definition.
ModelDefinition Base() {
  ModelDefinition d;
  d.name = "rig";
  d.parameters = {{"a", "m", "CG to front", 1.2, 0.0, 5.0},
                  {"b", "m", "CG to rear", 1.4, 0.0, 5.0},
                  {"k", "N/m", "corner stiffness", 20000.0, 0.0, 1e7}};
  DefinitionBody body;
  body.name = "body";
  body.mass = "1200";
  body.dofs = {"z", "pitch", "roll"};
  body.ixx = "450";
  body.iyy = "1800";
  body.points = {{"fl", "a", "0.75", "0"},
                 {"fr", "a", "-0.75", "0"},
                 {"rl", "-b", "0.75", "0"},
                 {"rr", "-b", "-0.75", "0"},
                 {"seat_base", "0.3", "0.4", "0.2"}};
  d.bodies.push_back(body);
  DefinitionBody seat;
  seat.name = "seat";
  seat.mass = "80";
  d.bodies.push_back(seat);
  d.inputs = {{"road_fl", "", "0", "left"}, {"road_rl", "", "a + b", "left"}};
  for (const char* corner : {"fl", "fr", "rl", "rr"}) {
    DefinitionConnection c;
    c.name = absl::StrCat("spring_", corner);
    c.from = corner;
    c.to = std::string(corner) == "fl" ? "road_fl" : (std::string(corner) == "rl" ? "road_rl" : "ground");
    c.elements = {{"linear_spring", absl::StrCat("k_", corner), {{"k", "k"}}},
                  {"linear_damper", absl::StrCat("c_", corner), {{"c", "1500"}}}};
    d.connections.push_back(c);
  }
  DefinitionConnection cushion;
  cushion.name = "cushion";
  cushion.from = "seat";
  cushion.to = "seat_base";
  cushion.elements = {{"linear_spring", "cushion_spring", {{"k", "60000"}}}};
  d.connections.push_back(cushion);
  return d;
}

absl::StatusOr<std::unique_ptr<CompiledModel>> Compile(const ModelDefinition& d) {
  ModelSpec spec;
  spec.definition = std::make_shared<const ModelDefinition>(d);
  return CompiledModel::Compile(spec);
}

// The error of compiling `d`, which must fail with INVALID_ARGUMENT.
std::string Refusal(const ModelDefinition& d) {
  absl::StatusOr<std::unique_ptr<CompiledModel>> m = Compile(d);
  EXPECT_FALSE(m.ok());
  if (m.ok()) return "";
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  return std::string(m.status().message());
}

TEST(Expression, FollowsPrecedenceAndNamesItsErrors) {
  const Expression::Names names = {{"l1", 0}, {"l2", 1}};
  const std::vector<double> values = {1.25, 2.5};
  EXPECT_EQ(Expression::Parse("l1 + l2 * 2", names)->Evaluate(values), 6.25);
  EXPECT_EQ(Expression::Parse("-(l1 - l2) / 2", names)->Evaluate(values), 0.625);
  EXPECT_EQ(Expression::Parse("- -3e-1", names)->Evaluate(values), 0.3);
  EXPECT_EQ(Expression::Parse("l2", names)->single_parameter(), 1);
  EXPECT_TRUE(Expression::Parse("2 * 3", names)->constant());
  EXPECT_THAT(std::string(Expression::Parse("l1 + l3", names).status().message()),
              HasSubstr("unknown parameter 'l3' in 'l1 + l3' (did you mean 'l1'?"));
  EXPECT_THAT(std::string(Expression::Parse("l1 +", names).status().message()),
              HasSubstr("expected a number, a parameter or '(' at character 5 of 'l1 +'"));
  EXPECT_THAT(std::string(Expression::Parse("(l1", names).status().message()),
              HasSubstr("expected ')'"));
  EXPECT_THAT(std::string(Expression::Parse("l1 l2", names).status().message()),
              HasSubstr("expected an operator or the end at character 4"));
}

TEST(DefinedTopology, ParametersAreTheDeclaredOnesThenBodyMassesThenElementRoles) {
  auto m = Compile(Base());
  ASSERT_TRUE(m.ok()) << m.status();
  std::vector<std::string> names = (*m)->ParameterNames();
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "k", "body.mass", "body.ixx", "body.iyy",
                                             "seat.mass", "c_fl.c", "c_fr.c", "c_rl.c", "c_rr.c",
                                             "cushion_spring.k"}));
  // A number in a role is that role's default.
  auto values = (*m)->Resolve({{"cushion_spring.k", 5e4}});
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_EQ((*values)[7], 1500.0);
  EXPECT_EQ((*values)[11], 5e4);
}

TEST(DefinedTopology, PointsMoveByTheSmallAngleKinematicsOfIso8855Axes) {
  auto m = Compile(Base());
  ASSERT_TRUE(m.ok()) << m.status();
  std::unique_ptr<DynamicModel> model = (*m)->Instantiate(*(*m)->Resolve({{"a", 1.1}}));
  EXPECT_EQ(model->dofs(), (std::vector<std::string>{"body.z", "body.pitch", "body.roll",
                                                     "seat"}));
  // dz = Z + y roll - x pitch at the front-left corner (x = a, y = 0.75); the connection to
  // the road input subtracts the input.
  const ModelConnection& fl = model->connections()[0];
  EXPECT_EQ(fl.dof, (std::vector<double>{1.0, -1.1, 0.75, 0.0}));
  EXPECT_EQ(fl.input, (std::vector<double>{-1.0, 0.0}));
  // The rear-right corner goes to ground: no input.
  const ModelConnection& rr = model->connections()[3];
  EXPECT_EQ(rr.dof, (std::vector<double>{1.0, 1.4, -0.75, 0.0}));
  EXPECT_EQ(rr.input, (std::vector<double>{0.0, 0.0}));
  // The cushion: seat minus the seat base on the body.
  EXPECT_EQ(model->connections()[4].dof, (std::vector<double>{-1.0, 0.3, -0.4, 1.0}));
  EXPECT_EQ(model->inputs()[1].axle_offset, 1.1 + 1.4);
  EXPECT_EQ(model->mass().diagonal(), Eigen::Vector4d(1200.0, 1800.0, 450.0, 80.0));
}

TEST(DefinedTopology, DefaultOutputsCoverEveryDofConnectionAndInput) {
  auto m = Compile(Base());
  ASSERT_TRUE(m.ok()) << m.status();
  const std::vector<std::string> names = (*m)->OutputNames();
  // 4 DOFs x 3 + 5 connections x 2 + 2 inputs.
  EXPECT_EQ(names.size(), 24u);
  EXPECT_EQ(names.front(), "body_z_disp");
  EXPECT_EQ((*m)->OutputIndex("body_pitch_acc"), 5);
  EXPECT_GE((*m)->OutputIndex("cushion_force"), 0);
  EXPECT_EQ(names.back(), "road_rl_disp");
}

TEST(DefinedTopology, RefusesBadNamesAndDuplicates) {
  ModelDefinition d = Base();
  d.name = "";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.name: '' is not a name"));
  d = Base();
  d.bodies[1].name = "body";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies[1].name: duplicate name 'body'"));
  d = Base();
  d.bodies[0].points[1].name = "fl";
  EXPECT_THAT(Refusal(d),
              HasSubstr("model.definition.bodies[0].points[1].name: duplicate name 'fl'"));
  d = Base();
  d.connections[1].name = "spring_fl";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.connections[1].name: duplicate "
                                    "connection 'spring_fl'"));
  d = Base();
  d.connections[1].elements[0].name = "k_fl";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[1].elements[0].name: duplicate element name"));
  d = Base();
  d.parameters[1].name = "a";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.parameters[1].name: duplicate parameter"));
  d = Base();
  d.name = "quarter_car";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.name: 'quarter_car' is a built-in model"));
}

TEST(DefinedTopology, RefusesMissingOrNonPositiveMassAndInertia) {
  ModelDefinition d = Base();
  d.bodies[1].mass = "";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies[1].mass: missing (kg)"));
  d = Base();
  d.bodies[1].mass = "-80";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies[1].mass: must be positive"));
  d = Base();
  d.bodies[0].ixx = "";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies[0].ixx: missing (kg m^2): the "
                                    "body has the DOF roll"));
  d = Base();
  d.bodies[0].iyy = "a - 2";  // negative at a's default of 1.2
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies[0].iyy: iyy of body body = -0.8"));
}

TEST(DefinedTopology, RefusesACandidateWhoseDerivedMassIsNotPositive) {
  ModelDefinition d = Base();
  d.bodies[1].mass = "100 * (a - 1)";
  auto m = Compile(d);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_TRUE((*m)->Resolve({{"a", 1.5}}).ok());
  absl::StatusOr<std::vector<double>> bad = (*m)->Resolve({{"a", 0.5}});
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(std::string(bad.status().message()),
              HasSubstr("mass of body seat = -50 kg (from '100 * (a - 1)') must be positive"));
}

TEST(DefinedTopology, RefusesGeometryThatIsNotFinite) {
  ModelDefinition d = Base();
  d.bodies[0].points[2].x = "1 / (a - 1.2)";  // a = 1.2 by default
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.bodies: x of point rl is inf"));
  d = Base();
  d.inputs[1].offset = "a / 0";
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.inputs: offset of input road_rl is inf"));
}

TEST(DefinedTopology, RefusesUnknownReferences) {
  ModelDefinition d = Base();
  d.bodies[0].dofs[1] = "pich";
  EXPECT_THAT(Refusal(d), HasSubstr("bodies[0].dofs[1]: unknown DOF 'pich' (did you mean "
                                    "'pitch'?"));
  d = Base();
  d.connections[0].from = "fll";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[0].from: unknown point 'fll' (did you mean "
                                    "'fl'?"));
  d = Base();
  d.connections[0].to = "road_f";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[0].to: unknown point or input 'road_f'"));
  d = Base();
  d.connections[0].from = "road_fl";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[0].from: 'road_fl' is an input"));
  d = Base();
  d.connections[0].elements[0].type = "linear_sprung";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[0].elements[0].type: unknown element type "
                                    "'linear_sprung'"));
  d = Base();
  d.connections[0].elements[0].parameters = {{"kk", "k"}};
  EXPECT_THAT(Refusal(d), HasSubstr("connections[0].elements[0].parameters.kk: unknown role"));
  d = Base();
  d.connections[0].elements[0].parameters = {{"k", "kk"}};
  EXPECT_THAT(Refusal(d), HasSubstr("parameters.k: 'kk' is neither a number nor a declared "
                                    "parameter (did you mean 'k'?"));
  d = Base();
  d.bodies[0].points[0].x = "a + c";
  EXPECT_THAT(Refusal(d), HasSubstr("bodies[0].points[0].x: unknown parameter 'c' in 'a + c'"));
  d = Base();
  d.inputs[0].kind = "rod";
  EXPECT_THAT(Refusal(d), HasSubstr("inputs[0].kind: unknown input kind 'rod' (did you mean "
                                    "'road'?"));
}

TEST(DefinedTopology, RefusesAConnectionToNothingOrToItself) {
  ModelDefinition d = Base();
  d.connections[4].to = "";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[4].to: missing: a point, a body, an input or "
                                    "'ground'"));
  d = Base();
  d.connections[4].from = "";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[4].from: missing: a point or a body"));
  d = Base();
  d.connections[4].to = "seat";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[4].to: the connection joins 'seat' to itself"));
  d = Base();
  d.connections[4].direction = "w";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[4].direction: unknown direction 'w'"));
}

TEST(DefinedTopology, RefusesAFreeMechanism) {
  // The seat's DOF with no connection at all.
  ModelDefinition d = Base();
  d.connections.pop_back();
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.connections: no connection restrains the "
                                    "DOF seat (a free mechanism)"));
  // Every corner on the centre line: roll is seen by nothing although each DOF has rows.
  d = Base();
  for (DefinitionPoint& p : d.bodies[0].points) p.y = "0";
  d.bodies[0].points[4].y = "0";
  EXPECT_THAT(Refusal(d), HasSubstr("no connection restrains the DOF body.roll"));
  // Two springs at the same point restrain heave and pitch only as one combination.
  d = Base();
  d.bodies[0].dofs = {"z", "pitch"};
  for (DefinitionPoint& p : d.bodies[0].points) p.x = "0.5";
  EXPECT_THAT(Refusal(d), HasSubstr("the connections leave a combination of body.z, body.pitch"));
}

// Once a segfault: with no connection at all the restraint check read an empty column.
TEST(DefinedTopology, RefusesAModelWithoutConnections) {
  ModelDefinition d;
  d.name = "m";
  d.bodies.push_back({"b", "1", {}, "", "", "", {}});
  EXPECT_THAT(Refusal(d), HasSubstr("no connection restrains the DOF b"));
}

TEST(DefinedTopology, RefusesAConnectionBetweenTwoPointsOfOneBody) {
  ModelDefinition d = Base();
  d.connections[4].from = "fl";
  d.connections[4].to = "rr";
  EXPECT_THAT(Refusal(d), HasSubstr("connections[4].to: 'fl' and 'rr' are on the same body body"));
}

// A role bound to a parameter keeps the role's own range (Maxwell's c must be >= 1e-3, where
// the element divides by it) at the default and for every candidate.
TEST(DefinedTopology, ARoleBoundToAParameterKeepsTheRolesRange) {
  ModelDefinition d = Base();
  d.parameters.push_back({"cd", "N s/m", "", 0.0, 0.0, 0.0});
  d.connections[4].elements.push_back({"maxwell", "mx", {{"c", "cd"}}});
  EXPECT_THAT(Refusal(d), HasSubstr("elements[1].parameters.c: parameter mx.c = 0 is outside"));
  d.parameters.back().default_value = 500.0;
  auto m = Compile(d);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_TRUE((*m)->Resolve({{"cd", 800.0}}).ok());
  absl::StatusOr<std::vector<double>> bad = (*m)->Resolve({{"cd", -5.0}});
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(std::string(bad.status().message()),
              HasSubstr("parameter mx.c = -5 is outside [0.001, "));
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("(from parameter cd)"));
}

TEST(DefinedTopology, RefusesDefaultOutputNamesThatMeet) {
  ModelDefinition d = Base();
  d.inputs.push_back({"seat_z", "", "", ""});  // its "seat_z_disp" is the seat's too
  EXPECT_THAT(Refusal(d), HasSubstr("model.definition.outputs: two outputs are called "
                                    "'seat_z_disp'"));
}

TEST(DefinedTopology, APlusSignedMassIsAPlainNumberAndBecomesAParameter) {
  ModelDefinition d = Base();
  d.bodies[1].mass = "+80";
  auto m = Compile(d);
  ASSERT_TRUE(m.ok()) << m.status();
  const std::vector<std::string> names = (*m)->ParameterNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "seat.mass"), names.end());
}

TEST(DefinedTopology, RefusesBadOutputs) {
  ModelDefinition d = Base();
  d.outputs = {{"seat_acc", "", "seat", "", "cushion", "", "z", "acceleration", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[0]: give exactly one of point, body, connection, "
                                    "input, element or terms (got 2)"));
  d.outputs = {{"seat_acc", "", "seet", "", "", "", "z", "acceleration", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[0].point: unknown point 'seet' (did you mean "
                                    "'seat'?"));
  d.outputs = {{"seat_acc", "", "seat", "", "", "", "z", "accel", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[0].quantity: unknown quantity 'accel'"));
  d.outputs = {{"seat_acc", "", "seat", "", "", "", "roll", "acceleration", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[0].direction: unknown direction 'roll'"));
  d.outputs = {{"yaw", "", "", "body", "", "", "yaw", "displacement", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[0].direction: body body has no DOF yaw"));
  d.outputs = {{"f", "", "", "", "cushion", "", "", "force", 0.0},
               {"f", "", "", "", "cushion", "", "", "rate", 0.0}};
  EXPECT_THAT(Refusal(d), HasSubstr("outputs[1].name: duplicate output 'f'"));
}

TEST(DefinedTopology, RefusesModelsOverTheSizeLimits) {
  ModelDefinition d = Base();
  d.bodies[0].dofs = {"x", "y", "z", "roll", "pitch", "yaw"};
  d.bodies[0].izz = "2000";
  for (int i = 0; i < DefinitionLimits::kMaxDofs - 5; ++i) {
    d.bodies.push_back({absl::StrCat("m", i), "1", {}, "", "", "", {}});
  }
  EXPECT_THAT(Refusal(d), HasSubstr("exceeds the limit of 1000 DOFs"));
}

// A chain of 200 masses, each on a spring to the next and the first to the road: the size the
// issue asks a worker to take, compiled and instantiated.
TEST(DefinedTopology, TwoHundredDofChainCompilesAndInstantiates) {
  ModelDefinition d;
  d.name = "chain";
  DefinitionInput road;
  road.name = "road";
  d.inputs.push_back(road);
  for (int i = 0; i < 200; ++i) {
    d.bodies.push_back({absl::StrCat("m", i), "10", {}, "", "", "", {}});
    DefinitionConnection c;
    c.name = absl::StrCat("k", i);
    c.from = absl::StrCat("m", i);
    c.to = i == 0 ? "road" : absl::StrCat("m", i - 1);
    c.elements = {{"linear_spring", absl::StrCat("s", i), {{"k", "1e5"}}}};
    d.connections.push_back(c);
  }
  auto m = Compile(d);
  ASSERT_TRUE(m.ok()) << m.status();
  std::unique_ptr<DynamicModel> model = (*m)->Instantiate(*(*m)->Resolve({}));
  EXPECT_EQ(model->num_dofs(), 200);
  EXPECT_EQ(model->connections()[150].dof[150], 1.0);
  EXPECT_EQ(model->connections()[150].dof[149], -1.0);
}

}  // namespace
}  // namespace sprung::sim
