#include "worker/sim/models/compiled_model.h"

#include <string>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

ModelSpec Spec(const std::string& topology) {
  ModelSpec spec;
  spec.topology = topology;
  return spec;
}

std::unique_ptr<CompiledModel> MustCompile(const ModelSpec& spec) {
  absl::StatusOr<std::unique_ptr<CompiledModel>> m = CompiledModel::Compile(spec);
  EXPECT_TRUE(m.ok()) << m.status();
  return m.ok() ? std::move(*m) : nullptr;
}

std::vector<std::string> Names(const CompiledModel& m) {
  std::vector<std::string> names;
  for (const ParameterInfo& p : m.parameters()) names.push_back(p.name);
  return names;
}

TEST(CompiledModel, UserElementRolesAreAddressedAsElementDotRoleAfterModelParameters) {
  ModelSpec spec = Spec("quarter_car");
  spec.connections = {{"suspension", false, {{"linear_spring", "helper", {{"k", 5000.0}}}}}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(Names(*m), (std::vector<std::string>{"ms", "mu", "ks", "cs", "kt", "ct", "helper.k"}));
  EXPECT_EQ(m->parameters()[6].unit, "N/m");
  absl::StatusOr<std::vector<double>> v = m->Resolve({{"helper.k", 7000.0}});
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_EQ((*v)[6], 7000.0);
  EXPECT_EQ((*m->Resolve({}))[6], 5000.0);  // the ElementSpec value is the base value
}

TEST(CompiledModel, BuiltInsActInParallelWithUserElementsUnlessReplaced) {
  ModelSpec spec = Spec("quarter_car");
  spec.connections = {{"suspension", false, {{"linear_spring", "helper", {{"k", 5000.0}}}}}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  std::unique_ptr<DynamicModel> model = m->Instantiate(*m->Resolve({}));
  const Connection& suspension = model->connections()[0].forces;
  EXPECT_EQ(suspension.num_elements(), 3);
  EXPECT_DOUBLE_EQ(suspension.Linearise().stiffness, 29300.0 + 5000.0);
  EXPECT_DOUBLE_EQ(suspension.Linearise().damping, 3000.0);
  spec.connections[0].replace_defaults = true;
  m = MustCompile(spec);
  model = m->Instantiate(*m->Resolve({}));
  EXPECT_EQ(model->connections()[0].forces.num_elements(), 1);
  EXPECT_DOUBLE_EQ(model->connections()[0].forces.Linearise().stiffness, 5000.0);
  EXPECT_DOUBLE_EQ(model->connections()[1].forces.Linearise().stiffness, 290000.0);
}

TEST(CompiledModel, FixedValuesOverrideDefaultsAndCandidatesOverrideFixedValues) {
  ModelSpec spec = Spec("quarter_car");
  spec.parameters = {{"ms", 300.0}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ((*m->Resolve({}))[0], 300.0);
  EXPECT_EQ((*m->Resolve({{"ms", 250.0}}))[0], 250.0);
  EXPECT_EQ(m->Instantiate(*m->Resolve({}))->mass()(0, 0), 300.0);
}

TEST(CompiledModel, HalfCarGeometryFollowsTheWheelbaseOfTheCandidate) {
  std::unique_ptr<CompiledModel> m = MustCompile(Spec("half_car"));
  ASSERT_NE(m, nullptr);
  std::unique_ptr<DynamicModel> model = m->Instantiate(*m->Resolve({{"l2", 1.5}}));
  ASSERT_EQ(model->num_inputs(), 2);
  EXPECT_EQ(model->inputs()[0].axle_offset, 0.0);
  EXPECT_DOUBLE_EQ(model->inputs()[1].axle_offset, 2.5);
  // Pitch is ISO 8855's (positive lowers the front): the front moves by z - l1 pitch.
  EXPECT_EQ(model->connections()[0].dof, (std::vector<double>{1.0, -1.0}));
  EXPECT_EQ(model->connections()[1].dof, (std::vector<double>{1.0, 1.5}));
  // K of the seed values: [k1 + k2, k2 l2 - k1 l1; ., k1 l1^2 + k2 l2^2].
  const Eigen::MatrixXd k = model->Stiffness();
  EXPECT_DOUBLE_EQ(k(0, 0), 29350.0 + 24730.0);
  EXPECT_DOUBLE_EQ(k(0, 1), 24730.0 * 1.5 - 29350.0);
  EXPECT_DOUBLE_EQ(k(1, 1), 29350.0 + 24730.0 * 2.25);
}

TEST(CompiledModel, StaticModelDimensionDecidesItsVariables) {
  ModelSpec spec = Spec("zdt1");
  spec.parameters = {{"n", 3.0}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->dynamic());
  EXPECT_EQ(Names(*m), (std::vector<std::string>{"n", "x1", "x2", "x3"}));
  std::vector<double> out(2);
  m->EvaluateStatic(*m->Resolve({{"x1", 0.25}, {"x2", 0.0}, {"x3", 0.0}}), out);
  EXPECT_DOUBLE_EQ(out[0], 0.25);
  EXPECT_DOUBLE_EQ(out[1], 0.5);  // 1 - sqrt(0.25)
  EXPECT_EQ(m->Resolve({{"n", 4.0}}).status().message(),
            "parameter n is fixed by the model (n = 3) and cannot change per candidate");
}

TEST(CompiledModel, ElementParametersOutsideTheirRangeAreRefusedPerCandidate) {
  ModelSpec spec = Spec("quarter_car");
  spec.connections = {{"tyre", false, {{"linear_damper", "extra", {{"c", -1.0}}}}}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->Resolve({}).status().message(),
            "parameter extra.c = -1 is outside [0, 1e+07] N s/m");
  EXPECT_TRUE(m->Resolve({{"extra.c", 10.0}}).ok());
}

std::string CompileError(const ModelSpec& spec) {
  absl::StatusOr<std::unique_ptr<CompiledModel>> m = CompiledModel::Compile(spec);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << m.status();
  return std::string(m.status().message());
}

TEST(CompiledModel, UnknownTopologySuggestsTheNearestAndListsEveryTopology) {
  const std::string message = CompileError(Spec("quarter_kar"));
  EXPECT_EQ(message.rfind("model.topology: unknown topology 'quarter_kar' (did you mean "
                          "'quarter_car'? known: quarter_car, half_car, ",
                          0),
            0u)
      << message;
  for (const Topology* t : Topologies()) {
    EXPECT_NE(message.find(t->info().name), std::string::npos) << t->info().name;
  }
  EXPECT_NE(CompileError(Spec("Half_Car")).find("did you mean 'half_car'?"), std::string::npos);
  EXPECT_EQ(CompileError(Spec("tricycle")).find("did you mean"), std::string::npos);
}

TEST(CompiledModel, UnknownConnectionElementAndRoleSuggestTheNearest) {
  ModelSpec spec = Spec("quarter_car");
  spec.connections = {{"suspensoin", false, {}}};
  EXPECT_EQ(CompileError(spec),
            "model.connections[0].name: unknown connection 'suspensoin' of model quarter_car "
            "(did you mean 'suspension'? known: suspension, tyre)");
  spec.connections = {{"suspension", false, {{"bump_stopp", "stop", {}}}}};
  EXPECT_NE(CompileError(spec).find("model.connections[0].elements[0].type: unknown element "
                                    "type 'bump_stopp' (did you mean 'bump_stop'? nearest of "),
            std::string::npos);
  spec.connections = {{"suspension", false, {{"linear_damper", "d", {{"C", 1.0}}}}}};
  EXPECT_EQ(CompileError(spec),
            "model.connections[0].elements[0].parameters.C: unknown role 'C' of element type "
            "linear_damper (did you mean 'c'? known: c)");
}

TEST(CompiledModel, UnknownFixedAndCandidateParametersSuggestTheNearest) {
  ModelSpec spec = Spec("quarter_car");
  spec.parameters = {{"kss", 1.0}};
  EXPECT_EQ(CompileError(spec),
            "model.parameters.kss: unknown parameter 'kss' of model quarter_car (did you mean "
            "'ks'? known: ms, mu, ks, cs, kt, ct)");
  spec.parameters.clear();
  spec.connections = {{"suspension", false, {{"linear_spring", "helper", {}}}}};
  std::unique_ptr<CompiledModel> m = MustCompile(spec);
  ASSERT_NE(m, nullptr);
  // A candidate may set element roles, so they are among the names it is offered.
  EXPECT_EQ(m->Resolve({{"helper.kk", 1.0}}).status().message(),
            "unknown parameter 'helper.kk' of model quarter_car (did you mean 'helper.k'? "
            "known: ms, mu, ks, cs, kt, ct, helper.k)");
  // A fixed model parameter may not, so they are not.
  spec.parameters = {{"helper.k", 1.0}};
  EXPECT_EQ(CompileError(spec),
            "model.parameters.helper.k: unknown parameter 'helper.k' of model quarter_car "
            "(known: ms, mu, ks, cs, kt, ct)");
}

}  // namespace
}  // namespace sprung::sim
