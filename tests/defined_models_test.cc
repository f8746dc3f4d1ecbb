// Model definitions as files (models/*.yaml, examples/models/*.yaml; docs/models.md): the two
// readers of the format agree on every file, and the 7-DOF full vehicle against what is known
// exactly (closed-form modes of a decoupled case, hand-built textbook matrices, their
// frequency response). The built-ins were held equal to the compiled topologies they replaced
// (bit-identical or within 7e-15) before those were removed; docs/models.md has the figures.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <complex>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "Eigen/Eigenvalues"
#include "unsupported/Eigen/MatrixFunctions"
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

sim::CandidateResult Simulate(const sim::EvaluateInput& in,
                              const std::map<std::string, double>& parameters) {
  auto prepared = sim::Prepare(in);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  if (!prepared.ok()) return {};
  sim::CandidateResult r = (*prepared)->Evaluate({"c", parameters});
  EXPECT_EQ(r.status, sim::EvaluationStatus::kOk) << r.message;
  return r;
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

// The size a worker must take: 200 equal masses in a chain, the first on a spring to a road
// input, each next one on a spring to the one before (fixed-free). Its modes are known exactly,
//   w_j = 2 sqrt(k / m) sin((2j - 1) pi / (2 (2N + 1))),  j = 1..N,
// and a step of the road runs through Prepare and Evaluate.
TEST(DefinedModels, TwoHundredDofChainHasTheClosedFormModesAndSimulates) {
  constexpr int kN = 200;
  constexpr double kMass = 10.0, kStiffness = 1e5;
  auto d = std::make_shared<sim::ModelDefinition>();
  d->name = "chain";
  d->inputs = {{"road", "", "", ""}};
  for (int i = 0; i < kN; ++i) {
    d->bodies.push_back({absl::StrCat("m", i), "10", {}, "", "", "", {}});
    sim::DefinitionConnection c;
    c.name = absl::StrCat("k", i);
    c.from = absl::StrCat("m", i);
    c.to = i == 0 ? "road" : absl::StrCat("m", i - 1);
    c.elements = {{"linear_spring", absl::StrCat("s", i), {{"k", "1e5"}}}};
    d->connections.push_back(c);
  }
  d->outputs = {{"base", "", "m0", "", "", "", "z", "displacement", 0.0},
                {"tip", "", absl::StrCat("m", kN - 1), "", "", "", "z", "displacement", 0.0}};
  sim::EvaluateInput in;
  in.model.definition = d;
  auto modes = sim::ModalAnalysis(in.model);
  ASSERT_TRUE(modes.ok()) << modes.status();
  ASSERT_EQ(modes->modes.size(), static_cast<size_t>(kN));
  for (int j : {1, 2, 100, kN}) {
    const double w = 2 * std::sqrt(kStiffness / kMass) * std::sin((2 * j - 1) * M_PI / (2 * (2 * kN + 1)));
    EXPECT_NEAR(modes->modes[j - 1].undamped_rad_s, w, 1e-9 * w) << "mode " << j;
  }
  sim::ScenarioSpec s;
  s.name = "step";
  s.duration = 0.2;
  s.sample_rate = 1000.0;
  s.excitation.type = "step";
  s.excitation.parameters = {{"height", 0.01}};
  in.scenarios = {s};
  in.metrics = {{"base_max", "", "base", "max_abs", 0, 0, 0, 0, ""},
                {"tip_max", "", "tip", "max_abs", 0, 0, 0, 0, ""}};
  const sim::CandidateResult r = Simulate(in, {});
  // The step travels along the chain at sqrt(k/m) = 100 masses per second, so in 0.2 s it
  // moves the first mass by about the step and has not reached the tip.
  EXPECT_GT(r.metrics.at("base_max"), 0.005);
  EXPECT_LT(r.metrics.at("tip_max"), 1e-6);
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

// On the two coherent ISO 8608 tracks with the rear wheels delayed by the wheelbase, the
// hand-built matrices are integrated exactly: the matrix exponential of the state matrix with a
// first-order hold of the four road inputs Sprung recorded (at 2 kHz). Heave, pitch and roll
// acceleration, suspension travel and tyre force RMS against Sprung's within 0.5 %.
TEST(DefinedModels, FullCarOnTwoCoherentTracksMatchesTheExactlyIntegratedHandBuiltModel) {
  auto d = std::make_shared<sim::ModelDefinition>(*LoadExample("full_car_7dof.yaml"));
  for (const char* road : {"road_rl", "road_rr"}) {
    d->outputs.push_back({road, "", "", "", "", road, "", "displacement", 0.0});
  }
  const HandFullCar car = HandBuilt(*d);
  sim::EvaluateInput in;
  in.model.definition = d;
  sim::ScenarioSpec s;
  s.name = "road";
  s.duration = 10.0;
  s.sample_rate = 2000.0;
  s.speed = 20.0;
  s.excitation = {"iso8608", {{"seed", 5.0}, {"track_width", 1.55}}, "C", {}, {}};
  in.scenarios = {s};
  const std::vector<std::string> roads = {"road_fl", "road_fr", "road_rl", "road_rr"};
  const std::vector<std::string> outputs = {"body_acc", "pitch_acc", "roll_acc", "travel_fl",
                                            "travel_rr", "tyre_force_fl"};
  for (const std::string& o : roads) in.series.push_back({"road", o});
  for (const std::string& o : outputs) in.series.push_back({"road", o});
  const sim::CandidateResult r = Simulate(in, {});
  ASSERT_EQ(r.series.size(), roads.size() + outputs.size());
  const std::vector<double>& fl = r.series[0].values;
  const std::vector<double>& fr = r.series[1].values;
  const std::vector<double>& rl = r.series[2].values;
  // The tracks differ (coherent, not equal) and the rear wheels see the front's road later.
  double track_difference = 0.0;
  for (size_t k = 0; k < fl.size(); ++k) track_difference += std::abs(fl[k] - fr[k]);
  EXPECT_GT(track_difference / fl.size(), 1e-4);
  const int delay = static_cast<int>(std::lround((Default(*d, "a") + Default(*d, "b")) / 20.0 *
                                                 2000.0));
  EXPECT_NEAR(rl[2000 + delay], fl[2000], 1e-3 * std::abs(fl[2000]) + 1e-6);

  // x = [q; q'], x' = A x + B u; over one sample u is linear, so z = [x; u; du/dt] has
  // z' = F z and x(k+1) = E11 x(k) + E12 u(k) + E13 (u(k+1) - u(k)) / h with E = exp(F h).
  const double h = 1.0 / s.sample_rate;
  const Eigen::MatrixXd minv = car.m.inverse();
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(22, 22);
  f.block(0, 7, 7, 7) = Eigen::MatrixXd::Identity(7, 7);
  f.block(7, 0, 7, 7) = -minv * car.k;
  f.block(7, 7, 7, 7) = -minv * car.c;
  f.block(7, 14, 7, 4) = minv * car.kt_in;
  f.block(14, 18, 4, 4) = Eigen::MatrixXd::Identity(4, 4);
  const Eigen::MatrixXd e = (f * h).exp();
  const size_t n = fl.size();
  std::vector<std::vector<double>> hand(outputs.size(), std::vector<double>(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(14);
  auto road_at = [&](size_t k) {
    Eigen::Vector4d u;
    for (int i = 0; i < 4; ++i) u[i] = r.series[i].values[k];
    return u;
  };
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector4d u = road_at(k);
    const Eigen::VectorXd q = x.head(7), qd = x.tail(7);
    const Eigen::VectorXd acc = minv * (-car.k * q - car.c * qd + car.kt_in * u);
    const Eigen::Vector4d corner = car.g * q.head(3);
    hand[0][k] = acc[0];
    hand[1][k] = acc[1];
    hand[2][k] = acc[2];
    hand[3][k] = corner[0] - q[3];
    hand[4][k] = corner[3] - q[6];
    hand[5][k] = car.kt_in(3, 0) * (u[0] - q[3]);
    if (k + 1 < n) {
      x = e.topLeftCorner(14, 14) * x + e.block(0, 14, 14, 4) * u +
          e.block(0, 18, 14, 4) * ((road_at(k + 1) - u) / h);
    }
  }
  auto rms = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double y : v) sum += y * y;
    return std::sqrt(sum / static_cast<double>(v.size()));
  };
  for (size_t o = 0; o < outputs.size(); ++o) {
    const double sprung = rms(r.series[roads.size() + o].values);
    const double exact = rms(hand[o]);
    std::printf("%-14s Sprung %.6g  exact %.6g  difference %.2e\n", outputs[o].c_str(), sprung,
                exact, std::abs(sprung - exact) / exact);
    EXPECT_NEAR(sprung, exact, 0.005 * exact) << outputs[o];
  }
}

}  // namespace
}  // namespace sprung
