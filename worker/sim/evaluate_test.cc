// PreparedRequest::Evaluate: per-candidate results against closed-form values.
#include "worker/sim/evaluate.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <thread>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/evaluate_test_util.h"

namespace sprung::sim {
namespace {

using testing::MakeCandidate;
using testing::QuarterCarSine;

// |body / road| of the seed-004 quarter car with suspension stiffness ks at f Hz.
double BodyGain(double ks, double f) {
  const double ms = 395, mu = 38, cs = 3000, kt = 290000, ct = 3100;
  const double w = 2 * std::numbers::pi * f;
  const std::complex<double> j(0, 1), susp = ks + j * w * cs, tyre = kt + j * w * ct;
  const std::complex<double> a11 = -ms * w * w + susp, a22 = -mu * w * w + susp + tyre;
  return std::abs(susp * tyre / (a11 * a22 - susp * susp));
}

std::unique_ptr<PreparedRequest> MustPrepare(const EvaluateInput& in) {
  absl::StatusOr<std::unique_ptr<PreparedRequest>> p = Prepare(in);
  EXPECT_TRUE(p.ok()) << p.status();
  return p.ok() ? std::move(*p) : nullptr;
}

TEST(Evaluate, BatchWithOneNegativeMassMarksOnlyThatCandidateInvalidOthersMatchTheory) {
  // max |body| over the last 4 s of a 2 Hz, 10 mm road sine is the steady-state amplitude.
  std::unique_ptr<PreparedRequest> p = MustPrepare(QuarterCarSine(2.0, 0.01, 12.0));
  ASSERT_NE(p, nullptr);
  const CandidateResult a = p->Evaluate(MakeCandidate("a", {{"ks", 20000.0}}));
  const CandidateResult bad = p->Evaluate(MakeCandidate("bad", {{"ms", -1.0}}));
  const CandidateResult c = p->Evaluate(MakeCandidate("c", {{"ks", 60000.0}}));
  EXPECT_EQ(bad.candidate_id, "bad");
  EXPECT_EQ(bad.status, EvaluationStatus::kInvalid);
  EXPECT_EQ(bad.message, "parameter ms = -1 is outside [1, 100000] kg");
  EXPECT_TRUE(bad.metrics.empty());
  for (const auto& [r, ks] : {std::pair{&a, 20000.0}, std::pair{&c, 60000.0}}) {
    ASSERT_EQ(r->status, EvaluationStatus::kOk) << r->message;
    ASSERT_EQ(r->metrics.count("sine/body_disp/max_abs"), 1u);
    // Sampled at 1 kHz the sampled peak of a 2 Hz sine is within 2e-5 of the true one.
    EXPECT_NEAR(r->metrics.at("sine/body_disp/max_abs"), 0.01 * BodyGain(ks, 2.0),
                0.005 * 0.01 * BodyGain(ks, 2.0))
        << r->candidate_id;
    EXPECT_GT(r->sim_seconds, 0.0);
  }
}

TEST(Evaluate, EachScenarioRunsUnderItsOwnSolverSettings) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 12.0);
  in.scenarios.push_back(in.scenarios[0]);
  in.scenarios[1].name = "loose";
  in.scenarios[1].solver = {"adaptive", 1e-3, 1e-5, 0.0};
  in.metrics[0].scenario = "sine";
  in.metrics.push_back(in.metrics[0]);
  in.metrics[1].scenario = "loose";
  std::unique_ptr<PreparedRequest> p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  const CandidateResult r = p->Evaluate(MakeCandidate("a", {}));
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  const double exact = r.metrics.at("sine/body_disp/max_abs");
  const double loose = r.metrics.at("loose/body_disp/max_abs");
  const double theory = 0.01 * BodyGain(29300.0, 2.0);
  EXPECT_NEAR(exact, theory, 0.005 * theory);
  EXPECT_NEAR(loose, theory, 0.005 * theory);
  // The loose tolerance shows: the two runs are different computations.
  EXPECT_NE(exact, loose);

  // Exact steps asked of a nonlinear model fail every candidate with the reason.
  in = QuarterCarSine(2.0, 0.01, 6.0);
  in.model.topology = "quarter_car_top_mount";
  in.scenarios[0].solver.method = "exact";
  p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  const CandidateResult f = p->Evaluate(MakeCandidate("f", {}));
  EXPECT_EQ(f.status, EvaluationStatus::kFailed);
  EXPECT_NE(f.message.find(
                "scenario 'sine': the exact method needs a linear or piecewise-linear model"),
            std::string::npos)
      << f.message;
}

TEST(Evaluate, NanAndUnknownParametersAreInvalidWithTheParameterNamed) {
  std::unique_ptr<PreparedRequest> p = MustPrepare(QuarterCarSine(2.0, 0.01, 6.0));
  ASSERT_NE(p, nullptr);
  CandidateResult r = p->Evaluate(MakeCandidate("n", {{"kt", std::nan("")}}));
  EXPECT_EQ(r.status, EvaluationStatus::kInvalid);
  EXPECT_EQ(r.message, "parameter kt = nan is not finite");
  r = p->Evaluate(MakeCandidate("u", {{"kss", 1.0}}));
  EXPECT_EQ(r.status, EvaluationStatus::kInvalid);
  EXPECT_EQ(r.message,
            "unknown parameter 'kss' of model quarter_car (did you mean 'ks'? known: ms, mu, ks, "
            "cs, kt, ct)");
}

TEST(Evaluate, OutOfRangeFixedValueFailsEveryCandidateButNotTheRequest) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 6.0);
  in.model.parameters = {{"mu", 0.0}};
  std::unique_ptr<PreparedRequest> p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->Evaluate(MakeCandidate("a", {})).message,
            "parameter mu = 0 is outside [0.1, 10000] kg");
  // A candidate may override the fixed value with a valid one.
  EXPECT_EQ(p->Evaluate(MakeCandidate("b", {{"mu", 40.0}})).status, EvaluationStatus::kOk);
}

TEST(Evaluate, UnstableNegativeStiffnessElementIsFailedWithTheTimeOfDivergence) {
  // A user-added spring, addressed as "<element>.<role>", makes the body statically unstable
  // when stiffer than about -23 kN/m net; a 50 mm step sets it off.
  EvaluateInput in;
  in.model.topology = "quarter_car";
  in.model.connections = {{"suspension", false, {{"linear_spring", "qzs", {{"k", 0.0}}}}}};
  ScenarioSpec s;
  s.name = "step";
  s.duration = 5.0;
  s.sample_rate = 200.0;
  s.excitation.type = "step";
  s.excitation.parameters = {{"height", 0.05}};
  in.scenarios = {s};
  MetricSpec m;
  m.output = "body_acc";
  m.kind = "rms";
  in.metrics = {m};
  std::unique_ptr<PreparedRequest> p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  const CandidateResult stable = p->Evaluate(MakeCandidate("stable", {{"qzs.k", -1e4}}));
  EXPECT_EQ(stable.status, EvaluationStatus::kOk) << stable.message;
  const CandidateResult unstable = p->Evaluate(MakeCandidate("unstable", {{"qzs.k", -1e5}}));
  EXPECT_EQ(unstable.status, EvaluationStatus::kFailed);
  EXPECT_EQ(unstable.message.rfind("scenario 'step': simulation diverged at t = ", 0), 0u)
      << unstable.message;
  EXPECT_TRUE(unstable.metrics.empty());
}

TEST(Evaluate, ScenarioBeyondTheLimitsMakesCandidatesInvalid) {
  Limits limits;
  limits.max_duration = 5.0;
  absl::StatusOr<std::unique_ptr<PreparedRequest>> p =
      Prepare(QuarterCarSine(2.0, 0.01, 6.0), limits);
  ASSERT_TRUE(p.ok()) << p.status();
  const CandidateResult r = (*p)->Evaluate(MakeCandidate("a", {}));
  EXPECT_EQ(r.status, EvaluationStatus::kInvalid);
  EXPECT_EQ(r.message, "scenarios[0].duration = 6 s exceeds the limit of 5 s");
}

TEST(Evaluate, Zdt1AtHalfAndZerosGivesF1HalfAndF2OneMinusRootHalf) {
  EvaluateInput in;
  in.model.topology = "zdt1";
  in.model.parameters = {{"n", 5}};
  std::unique_ptr<PreparedRequest> p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  // g = 1 + 9 sum(x2..xn) / (n - 1) = 1; f1 = x1; f2 = g (1 - sqrt(f1 / g)).
  const CandidateResult r =
      p->Evaluate(MakeCandidate("z", {{"x1", 0.5}, {"x2", 0}, {"x3", 0}, {"x4", 0}, {"x5", 0}}));
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_DOUBLE_EQ(r.metrics.at("f1"), 0.5);
  EXPECT_DOUBLE_EQ(r.metrics.at("f2"), 1.0 - std::sqrt(0.5));
  EXPECT_EQ(p->Evaluate(MakeCandidate("big", {{"x6", 0.0}})).message,
            "unknown parameter 'x6' of model zdt1 (did you mean 'x1'? known: n, x1, x2, x3, x4, "
            "x5)");
  EXPECT_EQ(p->Evaluate(MakeCandidate("n", {{"n", 6}})).status, EvaluationStatus::kInvalid);
  EXPECT_EQ(p->Evaluate(MakeCandidate("out", {{"x1", 1.5}})).message,
            "parameter x1 = 1.5 is outside [0, 1]");
}

TEST(Evaluate, HalfCarRearInputLagsByWheelbaseOverSpeedAlsoForACandidateWheelbase) {
  EvaluateInput in;
  in.model.topology = "half_car";
  ScenarioSpec s;
  s.name = "step";
  s.duration = 1.0;
  s.sample_rate = 1000.0;
  s.speed = 10.0;
  s.excitation.type = "step";
  s.excitation.parameters = {{"height", 0.05}, {"time", 0.1}};
  in.scenarios = {s};
  in.series = {{"step", "rear_road"}, {"step", "front_road"}};
  std::unique_ptr<PreparedRequest> p = MustPrepare(in);
  ASSERT_NE(p, nullptr);
  // Front at 0.1 s; rear (l1 + l2) / v later: 2.43 m -> 0.243 s, 2.93 m -> 0.293 s.
  for (const auto& [l2, rear_start] : {std::pair{1.43, 0.343}, std::pair{1.93, 0.393}}) {
    const CandidateResult r = p->Evaluate(MakeCandidate("c", {{"l2", l2}}));
    ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
    ASSERT_EQ(r.series.size(), 2u);
    EXPECT_EQ(r.series[0].output, "rear_road");
    EXPECT_EQ(r.series[0].sample_rate, 1000.0);
    ASSERT_EQ(r.series[0].values.size(), 1000u);
    const auto first_nonzero = [](const std::vector<double>& v) {
      size_t k = 0;
      while (k < v.size() && v[k] == 0.0) ++k;
      return static_cast<double>(k) / 1000.0;
    };
    EXPECT_NEAR(first_nonzero(r.series[1].values), 0.1, 1.5e-3);
    EXPECT_NEAR(first_nonzero(r.series[0].values), rear_start, 1.5e-3) << "l2 = " << l2;
  }
}

TEST(Evaluate, ConcurrentEvaluationsGiveTheSameResultsAsSequentialOnes) {
  std::unique_ptr<PreparedRequest> p = MustPrepare(QuarterCarSine(3.0, 0.01, 5.0));
  ASSERT_NE(p, nullptr);
  std::vector<Candidate> candidates;
  for (int i = 0; i < 4; ++i) {
    candidates.push_back(MakeCandidate(std::to_string(i), {{"cs", 1000.0 + 500.0 * i}}));
  }
  std::vector<CandidateResult> sequential, concurrent(candidates.size());
  for (const Candidate& c : candidates) sequential.push_back(p->Evaluate(c));
  std::vector<std::thread> threads;
  for (size_t i = 0; i < candidates.size(); ++i) {
    threads.emplace_back([&, i] { concurrent[i] = p->Evaluate(candidates[i]); });
  }
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < candidates.size(); ++i) {
    EXPECT_EQ(concurrent[i].status, EvaluationStatus::kOk);
    EXPECT_EQ(concurrent[i].metrics, sequential[i].metrics) << i;
  }
  EXPECT_NE(sequential[0].metrics, sequential[3].metrics);
}

// A half car on 3 s of class C road at 1 kHz (three blocks of recorded outputs, a shared input
// grid): the RMS of every output and three bands of bounce_acc's spectrum.
EvaluateInput HalfCarOnRoadEveryOutput() {
  EvaluateInput in;
  in.model.topology = "half_car";
  ScenarioSpec road;
  road.name = "road";
  road.duration = 3.0;
  road.sample_rate = 1000.0;
  road.speed = 20.0;
  road.excitation.type = "iso8608";
  road.excitation.road_class = "C";
  in.scenarios.push_back(road);
  for (const OutputInfo& o : GetCatalogue().models[1].outputs) {
    MetricSpec m;
    m.output = o.name;
    m.kind = "rms";
    in.metrics.push_back(m);
  }
  for (const auto& [lo, hi] : {std::pair{0.5, 2.0}, std::pair{2.0, 8.0}, std::pair{8.0, 20.0}}) {
    MetricSpec m;
    m.name = absl::StrCat("band_", lo);
    m.output = "bounce_acc";
    m.kind = "psd_band";
    m.f_low = lo;
    m.f_high = hi;
    in.metrics.push_back(m);
  }
  return in;
}

TEST(Evaluate, ACandidateEvaluatedAgainThroughTheSamePlanOrAFreshOneGivesTheSameMetricsBitForBit) {
  // The second and later candidates of a plan read the road from the plan's shared grid and
  // their bands from one spectrum; the determinism contract wants the same bits as the first.
  const EvaluateInput in = HalfCarOnRoadEveryOutput();
  ASSERT_EQ(GetCatalogue().models[1].name, "half_car");
  std::unique_ptr<PreparedRequest> plan = MustPrepare(in), fresh = MustPrepare(in);
  ASSERT_NE(plan, nullptr);
  const Candidate c = MakeCandidate("c", {{"l2", 1.6}});  // a wheelbase: a delayed rear road
  const CandidateResult first = plan->Evaluate(c);
  ASSERT_EQ(first.status, EvaluationStatus::kOk) << first.message;
  EXPECT_EQ(first.metrics.size(), in.metrics.size());
  for (int again = 0; again < 2; ++again) EXPECT_EQ(plan->Evaluate(c).metrics, first.metrics);
  EXPECT_EQ(fresh->Evaluate(c).metrics, first.metrics);
}

TEST(Evaluate, ExactStepsGiveRk4sMetricsOnARoadWithin1e6Relative) {
  // Two methods, so closeness, not equality: the exact path (block output products, the
  // shared grid) against RK4 at a 2e-5 s step, whose own error here is below 1e-9.
  const EvaluateInput in = HalfCarOnRoadEveryOutput();
  SolverOptions rk4;
  rk4.method = SolverOptions::Method::kRungeKutta4;
  rk4.max_step = 2e-5;
  absl::StatusOr<std::unique_ptr<PreparedRequest>> exact = Prepare(in), reference =
      Prepare(in, {}, rk4);
  ASSERT_TRUE(exact.ok() && reference.ok());
  const Candidate c = MakeCandidate("c", {});
  for (int run = 0; run < 2; ++run) {  // the second run reads the cached grid
    const CandidateResult a = (*exact)->Evaluate(c), b = (*reference)->Evaluate(c);
    ASSERT_EQ(a.status, EvaluationStatus::kOk) << a.message;
    ASSERT_EQ(b.status, EvaluationStatus::kOk) << b.message;
    for (const auto& [name, value] : b.metrics) {
      if (value == 0.0) {
        EXPECT_EQ(a.metrics.at(name), 0.0) << name;
        continue;
      }
      EXPECT_NEAR(a.metrics.at(name) / value, 1.0, 1e-6) << name << " run " << run;
    }
  }
}

}  // namespace
}  // namespace sprung::sim
