// The built-in models written as definitions (models/*.yaml, the format of docs/models.md) give
// what the compiled topologies give: every output's series on an ISO 8608 road and on a cleat,
// for default and changed parameters and with a user element added, within 1e-12 of the
// series' peak; and the modal analysis (frequencies, damping ratios, |mode shapes|) within
// 1e-12 relative. The defined half car's pitch is ISO 8855's, the negative of the compiled
// one's, so its mode shapes are compared in magnitude.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <complex>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "Eigen/Eigenvalues"
#include "absl/strings/str_cat.h"
#include "cli/client/proto_file.h"
#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"
#include "sprung/v1/model_definition.pb.h"
#include "tests/support/binaries.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/modal.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/models/definition_yaml.h"

namespace sprung {
namespace {

constexpr double kTolerance = 1e-12;

// models/<name>.yaml, renamed (a definition may not take a built-in's name).
std::shared_ptr<const sim::ModelDefinition> LoadDefinition(const std::string& name) {
  absl::StatusOr<std::string> source = testing::SourceDir();
  EXPECT_TRUE(source.ok()) << source.status();
  v1::ModelDefinition proto;
  const absl::Status read =
      cli::ReadMessageFile(absl::StrCat(*source, "/models/", name, ".yaml"), &proto);
  EXPECT_TRUE(read.ok()) << read;
  sim::ModelDefinition definition = worker::ToSim(proto);
  EXPECT_EQ(definition.name, name);
  definition.name = name + "_defined";
  return std::make_shared<const sim::ModelDefinition>(std::move(definition));
}

sim::ScenarioSpec Road() {
  sim::ScenarioSpec s;
  s.name = "road";
  s.duration = 6.0;
  s.sample_rate = 500.0;
  s.speed = 20.0;
  s.excitation.type = "iso8608";
  s.excitation.road_class = "C";
  s.excitation.parameters = {{"seed", 7.0}};
  return s;
}

sim::ScenarioSpec Cleat() {
  sim::ScenarioSpec s;
  s.name = "cleat";
  s.duration = 3.0;
  s.sample_rate = 1000.0;
  s.speed = 10.0;
  s.excitation.type = "cleat";
  s.excitation.parameters = {{"height", 0.03}, {"length", 0.2}, {"distance", 2.0}};
  return s;
}

// Every output of every scenario, recorded.
sim::EvaluateInput Request(sim::ModelSpec model) {
  sim::EvaluateInput in;
  in.model = std::move(model);
  in.scenarios = {Road(), Cleat()};
  auto compiled = sim::CompiledModel::Compile(in.model);
  EXPECT_TRUE(compiled.ok()) << compiled.status();
  for (const sim::ScenarioSpec& s : in.scenarios) {
    for (const std::string& output : (*compiled)->OutputNames()) {
      in.series.push_back({s.name, output});
      in.metrics.push_back({"", s.name, output, "rms", 0, 0, 0, 0, ""});
    }
  }
  return in;
}

sim::CandidateResult Simulate(const sim::EvaluateInput& in,
                         const std::map<std::string, double>& parameters) {
  auto prepared = sim::Prepare(in);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  sim::CandidateResult r = (*prepared)->Evaluate({"c", parameters});
  EXPECT_EQ(r.status, sim::EvaluationStatus::kOk) << r.message;
  return r;
}

void ExpectSameSeries(const sim::CandidateResult& compiled, const sim::CandidateResult& defined) {
  ASSERT_EQ(compiled.series.size(), defined.series.size());
  for (size_t i = 0; i < compiled.series.size(); ++i) {
    const std::vector<double>& a = compiled.series[i].values;
    const std::vector<double>& b = defined.series[i].values;
    const std::string what = absl::StrCat(compiled.series[i].scenario, "/",
                                          compiled.series[i].output);
    ASSERT_EQ(defined.series[i].output, compiled.series[i].output);
    ASSERT_EQ(a.size(), b.size()) << what;
    // An output that never moves (the yaw of a symmetric cab) must stay exactly 0.
    double peak = 0.0;
    for (double v : a) peak = std::max(peak, std::abs(v));
    double worst = 0.0;
    for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    EXPECT_LE(worst, kTolerance * peak) << what << ": peak " << peak;
  }
  for (const auto& [name, value] : compiled.metrics) {
    EXPECT_NEAR(defined.metrics.at(name), value, kTolerance * std::abs(value)) << name;
  }
}

void ExpectSameModes(const sim::ModelSpec& compiled, const sim::ModelSpec& defined,
                     const std::map<std::string, double>& parameters) {
  auto a = sim::ModalAnalysis(compiled, parameters);
  auto b = sim::ModalAnalysis(defined, parameters);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  ASSERT_EQ(a->modes.size(), b->modes.size());
  for (size_t m = 0; m < a->modes.size(); ++m) {
    const sim::Mode& x = a->modes[m];
    const sim::Mode& y = b->modes[m];
    EXPECT_NEAR(y.undamped_hz, x.undamped_hz, kTolerance * x.undamped_hz) << "mode " << m;
    EXPECT_NEAR(y.damped_hz, x.damped_hz, kTolerance * x.undamped_hz) << "mode " << m;
    EXPECT_NEAR(y.damping_ratio, x.damping_ratio, kTolerance) << "mode " << m;
    ASSERT_EQ(x.shape.size(), y.shape.size());
    for (size_t i = 0; i < x.shape.size(); ++i) {
      EXPECT_NEAR(std::abs(y.shape[i]), std::abs(x.shape[i]), kTolerance) << "mode " << m;
    }
  }
}

void ExpectDefinitionMatchesCompiled(const std::string& name,
                                     const std::map<std::string, double>& changed,
                                     const sim::ConnectionSpec& added) {
  sim::ModelSpec compiled;
  compiled.topology = name;
  sim::ModelSpec defined;
  defined.definition = LoadDefinition(name);
  {
    SCOPED_TRACE("default parameters");
    ExpectSameSeries(Simulate(Request(compiled), {}), Simulate(Request(defined), {}));
    ExpectSameModes(compiled, defined, {});
  }
  {
    SCOPED_TRACE("changed parameters");
    ExpectSameSeries(Simulate(Request(compiled), changed), Simulate(Request(defined), changed));
    ExpectSameModes(compiled, defined, changed);
  }
  {
    SCOPED_TRACE("a user element added");
    compiled.connections = {added};
    defined.connections = {added};
    ExpectSameSeries(Simulate(Request(compiled), changed), Simulate(Request(defined), changed));
  }
}

TEST(DefinedModels, QuarterCarDefinitionEqualsCompiledOnRoadCleatAndModes) {
  ExpectDefinitionMatchesCompiled(
      "quarter_car", {{"ks", 41000.0}, {"ms", 310.0}, {"ct", 0.0}},
      {"suspension", false, {{"bump_stop", "stop", {{"gap_compression", 0.004}, {"gap_rebound", 0.004}, {"k", 2e5}}}}});
}

TEST(DefinedModels, Cab3DofDefinitionEqualsCompiledOnRoadCleatAndModes) {
  ExpectDefinitionMatchesCompiled(
      "cab_3dof", {{"lc1", 0.8}, {"lcfr", 0.6}, {"k_rl", 26000.0}, {"rx", -0.2}},
      {"fr", false, {{"bump_stop", "fr_stop", {{"gap_compression", 0.002}, {"k", 5e5}}}}});
}

TEST(DefinedModels, Cab6DofDefinitionEqualsCompiledOnRoadCleatAndModes) {
  ExpectDefinitionMatchesCompiled(
      "cab_6dof", {{"h", 0.5}, {"lf", 1.3}, {"front_k1", 3500.0}, {"seat_y", -0.4}},
      {"fl_lat", false, {{"bump_stop", "lat_stop", {{"gap_rebound", 0.001}, {"k", 1e6}}}}});
}

TEST(DefinedModels, QuarterCarTopMountDefinitionEqualsCompiledOnRoadCleatAndModes) {
  ExpectDefinitionMatchesCompiled(
      "quarter_car_top_mount", {{"ke3", 1.0e10}, {"c", 1800.0}, {"mb", 300.0}},
      {"strut", false, {{"linear_damper", "parallel", {{"c", 200.0}}}}});
}

TEST(DefinedModels, HalfCarDefinitionEqualsCompiledOnRoadCleatAndModes) {
  ExpectDefinitionMatchesCompiled(
      "half_car", {{"l1", 1.2}, {"l2", 1.3}, {"k2", 31000.0}, {"J", 2100.0}},
      {"rear", true, {{"linear_spring", "soft", {{"k", 18000.0}}},
                      {"digressive_damper", "rear_dd", {}}}});
}

// The worker reads the catalogue with the sim library's own YAML reader; the CLI sends a
// user's file through the protobuf JSON mapping. Both must read every definition alike.
TEST(DefinedModels, TheSimReaderAndTheProtoMappingReadEveryDefinitionFileAlike) {
  absl::StatusOr<std::string> source = testing::SourceDir();
  ASSERT_TRUE(source.ok()) << source.status();
  int files = 0;
  for (const char* folder : {"/models", "/examples/models"}) {
    for (const auto& entry : std::filesystem::directory_iterator(*source + folder)) {
      if (entry.path().extension() != ".yaml") continue;
      SCOPED_TRACE(entry.path().string());
      ++files;
      v1::ModelDefinition by_proto;
      ASSERT_TRUE(cli::ReadMessageFile(entry.path().string(), &by_proto).ok());
      absl::StatusOr<std::string> text = cli::ReadTextFile(entry.path().string());
      ASSERT_TRUE(text.ok());
      absl::StatusOr<sim::ModelDefinition> by_sim =
          sim::ParseDefinitionYaml(*text, entry.path().string());
      ASSERT_TRUE(by_sim.ok()) << by_sim.status();
      // Both through ToProto, so number formatting ("1.50" or 1.5) does not count.
      std::string difference;
      google::protobuf::util::MessageDifferencer differ;
      differ.ReportDifferencesToString(&difference);
      EXPECT_TRUE(differ.Compare(worker::ToProto(worker::ToSim(by_proto)),
                                 worker::ToProto(*by_sim)))
          << difference;
    }
  }
  EXPECT_GE(files, 7);
}

// ---- The 7-DOF full vehicle of examples/models/full_car_7dof.yaml.

std::shared_ptr<const sim::ModelDefinition> LoadExample(const std::string& file) {
  absl::StatusOr<std::string> source = testing::SourceDir();
  EXPECT_TRUE(source.ok()) << source.status();
  v1::ModelDefinition proto;
  const absl::Status read =
      cli::ReadMessageFile(absl::StrCat(*source, "/examples/models/", file), &proto);
  EXPECT_TRUE(read.ok()) << read;
  return std::make_shared<const sim::ModelDefinition>(worker::ToSim(proto));
}

double Default(const sim::ModelDefinition& d, const std::string& name) {
  for (const sim::DefinitionParameter& p : d.parameters) {
    if (p.name == name) return p.default_value;
  }
  ADD_FAILURE() << "no parameter " << name;
  return 0.0;
}

// A body in heave, pitch and roll on four corner springs to ground with kf a = kr b: the three
// motions decouple, with w^2 = 2 (kf + kr) / m, 2 (kf a^2 + kr b^2) / Iyy and
// 2 (kf (tf/2)^2 + kr (tr/2)^2) / Ixx.
TEST(DefinedModels, BodyOnFourSpringsHasTheClosedFormHeavePitchAndRollModes) {
  const double m = 1400, ixx = 460, iyy = 2100, a = 1.5, b = 1.2, tf = 1.6, tr = 1.5;
  const double kf = 20000, kr = kf * a / b;
  auto d = std::make_shared<sim::ModelDefinition>();
  d->name = "body_on_springs";
  sim::DefinitionBody body;
  body.name = "body";
  body.mass = "1400";
  body.dofs = {"z", "pitch", "roll"};
  body.ixx = "460";
  body.iyy = "2100";
  body.points = {{"fl", "1.5", "0.8", ""}, {"fr", "1.5", "-0.8", ""},
                 {"rl", "-1.2", "0.75", ""}, {"rr", "-1.2", "-0.75", ""}};
  d->bodies = {body};
  for (const char* corner : {"fl", "fr", "rl", "rr"}) {
    const bool front = corner[0] == 'f';
    sim::DefinitionConnection c;
    c.name = corner;
    c.from = corner;
    c.to = "ground";
    c.elements = {{"linear_spring", absl::StrCat("k_", corner),
                   {{"k", absl::StrCat(front ? kf : kr)}}}};
    d->connections.push_back(c);
  }
  sim::ModelSpec spec;
  spec.definition = d;
  auto modes = sim::ModalAnalysis(spec);
  ASSERT_TRUE(modes.ok()) << modes.status();
  std::vector<double> expected = {
      std::sqrt(2 * (kf + kr) / m), std::sqrt(2 * (kf * a * a + kr * b * b) / iyy),
      std::sqrt(2 * (kf * tf * tf / 4 + kr * tr * tr / 4) / ixx)};
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(modes->modes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(modes->modes[i].undamped_rad_s, expected[i], 1e-9 * expected[i]) << "mode " << i;
  }
}

// The textbook 7-DOF full car written out by hand: corner geometry G (body DOFs z, pitch,
// roll -> corner heights), suspension and tyre matrices, so M q'' + C q' + K q = Kt u.
struct HandFullCar {
  Eigen::MatrixXd m, c, k, kt_in;  // kt_in: 7 x 4, road inputs fl, fr, rl, rr
  Eigen::MatrixXd g;               // 4 x 3
};

HandFullCar HandBuilt(const sim::ModelDefinition& d) {
  auto p = [&](const char* name) { return Default(d, name); };
  const double a = p("a"), b = p("b"), tf = p("tf"), tr = p("tr");
  HandFullCar car;
  car.g.resize(4, 3);
  // Positive pitch lowers the front, positive roll raises the left (ISO 8855).
  car.g << 1, -a, tf / 2, 1, -a, -tf / 2, 1, b, tr / 2, 1, b, -tr / 2;
  const Eigen::Vector4d ks(p("ks_f"), p("ks_f"), p("ks_r"), p("ks_r"));
  const Eigen::Vector4d cs(p("cs_f"), p("cs_f"), p("cs_r"), p("cs_r"));
  const Eigen::Vector4d mu(p("mu_f"), p("mu_f"), p("mu_r"), p("mu_r"));
  const double kt = p("kt");
  car.m = Eigen::MatrixXd::Zero(7, 7);
  car.m.diagonal() << p("m"), p("Iyy"), p("Ixx"), mu;
  auto assemble = [&](const Eigen::Vector4d& s, double tyre) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(7, 7);
    out.topLeftCorner(3, 3) = car.g.transpose() * s.asDiagonal() * car.g;
    out.topRightCorner(3, 4) = -car.g.transpose() * s.asDiagonal();
    out.bottomLeftCorner(4, 3) = -(s.asDiagonal() * car.g);
    out.bottomRightCorner(4, 4) = s.asDiagonal();
    out.bottomRightCorner(4, 4).diagonal().array() += tyre;
    return out;
  };
  car.k = assemble(ks, kt);
  car.c = assemble(cs, 0.0);
  car.kt_in = Eigen::MatrixXd::Zero(7, 4);
  car.kt_in.bottomRows(4) = kt * Eigen::MatrixXd::Identity(4, 4);
  return car;
}

TEST(DefinedModels, FullCarModesEqualTheHandBuiltSevenDofMatrices) {
  std::shared_ptr<const sim::ModelDefinition> d = LoadExample("full_car_7dof.yaml");
  const HandFullCar car = HandBuilt(*d);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(car.k, car.m);
  sim::ModelSpec spec;
  spec.definition = d;
  auto modes = sim::ModalAnalysis(spec);
  ASSERT_TRUE(modes.ok()) << modes.status();
  ASSERT_EQ(modes->modes.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    const double w = std::sqrt(eig.eigenvalues()[i]);
    EXPECT_NEAR(modes->modes[i].undamped_rad_s, w, 1e-9 * w) << "mode " << i;
  }
}

// Each road input a sine of its own phase (so heave, pitch and roll all move), at a body and a
// wheel-hop frequency: the simulated RMS over whole periods after the transient against the
// steady-state amplitude / sqrt(2) of the hand-built matrices' complex frequency response.
TEST(DefinedModels, FullCarRmsResponseMatchesTheHandBuiltFrequencyResponseWithinHalfAPercent) {
  std::shared_ptr<const sim::ModelDefinition> d = LoadExample("full_car_7dof.yaml");
  const HandFullCar car = HandBuilt(*d);
  const std::vector<std::string> roads = {"road_fl", "road_fr", "road_rl", "road_rr"};
  const Eigen::Vector4d phase(0.0, 1.1, 2.3, -0.7);
  const double amplitude = 0.01;
  for (double f : {1.25, 10.0}) {
    SCOPED_TRACE(absl::StrCat(f, " Hz"));
    sim::EvaluateInput in;
    in.model.definition = d;
    sim::ScenarioSpec s;
    s.name = "sine";
    s.duration = 12.0;
    s.sample_rate = 1000.0;
    for (int i = 0; i < 4; ++i) {
      s.channels[roads[i]] = {
          "sine", {{"amplitude", amplitude}, {"frequency", f}, {"phase", phase[i]}}, "", {}, {}};
    }
    in.scenarios = {s};
    const std::vector<std::string> outputs = {"body_acc", "pitch_acc", "roll_acc", "travel_fl",
                                              "travel_rr", "tyre_force_fl", "body_rr_acc"};
    for (const std::string& o : outputs) in.metrics.push_back({o, "", o, "rms", 0, 0, 8.0, 12.0, ""});
    const sim::CandidateResult r = Simulate(in, {});

    const double w = 2 * M_PI * f;
    Eigen::Vector4cd u;
    for (int i = 0; i < 4; ++i) u[i] = std::polar(amplitude, phase[i] - M_PI / 2);  // sin
    const std::complex<double> iw(0.0, w);
    const Eigen::MatrixXcd dynamic = car.k.cast<std::complex<double>>() +
                                     iw * car.c.cast<std::complex<double>>() -
                                     w * w * car.m.cast<std::complex<double>>();
    const Eigen::VectorXcd x = dynamic.lu().solve(car.kt_in.cast<std::complex<double>>() * u);
    const Eigen::VectorXcd acc = -w * w * x;
    const Eigen::Vector4cd corner = car.g * x.head(3);
    const Eigen::Vector4cd corner_acc = car.g * acc.head(3);
    const std::map<std::string, std::complex<double>> expected = {
        {"body_acc", acc[0]},
        {"pitch_acc", acc[1]},
        {"roll_acc", acc[2]},
        {"travel_fl", corner[0] - x[3]},
        {"travel_rr", corner[3] - x[6]},
        {"tyre_force_fl", car.kt_in(3, 0) * (u[0] - x[3])},
        {"body_rr_acc", corner_acc[3]},
    };
    for (const auto& [name, phasor] : expected) {
      const double rms = std::abs(phasor) / std::sqrt(2.0);
      EXPECT_NEAR(r.metrics.at(name), rms, 0.005 * rms) << name;
    }
  }
}

}  // namespace
}  // namespace sprung
