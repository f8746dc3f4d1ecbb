// Exact steps with located switches (piecewise_step.h) against what is known exactly: the
// closed-form bounce of an undamped mass on a linear stop (free arcs and contact arcs joined at
// the contact instants), for a soft stop, for a 3e9 N/m one and for a graze shorter than a
// step; and against fine reference solutions of other methods for a damper knee and for the
// quarter car on its bump stop over a class C road.
#include "worker/sim/solver/piecewise_step.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/elements/bump_stop.h"
#include "worker/sim/elements/linear_damper.h"
#include "worker/sim/elements/linear_spring.h"
#include "worker/sim/elements/travel_elements.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/solver/test_util.h"

namespace sprung::sim {
namespace {

using Method = SolverOptions::Method;

// One mass on a spring to the input (deflection q - u) and a second connection (deflection q)
// carrying `extra`; outputs q and q'.
class OneMass final : public DynamicModel {
 public:
  OneMass(double mass, double k, std::unique_ptr<ForceElement> extra, double c = 0.0)
      : DynamicModel({"x"}, Eigen::MatrixXd::Constant(1, 1, mass), {{"u"}},
                     Connections(k, c, std::move(extra)), 2) {}
  void Outputs(const Snapshot& s, double* out) const override {
    out[0] = s.q[0];
    out[1] = s.qd[0];
  }

 private:
  static std::vector<ModelConnection> Connections(double k, double c,
                                                  std::unique_ptr<ForceElement> extra) {
    std::vector<ModelConnection> out;
    Connection spring("spring");
    spring.Add(std::make_unique<LinearSpring>(k));
    if (c != 0.0) spring.Add(std::make_unique<LinearDamper>(c));
    out.push_back({std::move(spring), {1.0}, {-1.0}});
    Connection stop("stop");
    stop.Add(std::move(extra));
    out.push_back({std::move(stop), {1.0}, {0.0}});
    return out;
  }
};

// The input steps to H at t = 0: the mass, at rest at 0, swings about H, x = H (1 - cos w1 t),
// until it meets the stop at x = g (H < g < 2 H); in contact it swings about
// x_eq = (k1 H + k2 g) / (k1 + k2) at w2 = sqrt((k1 + k2) / m) and leaves at x = g with the
// opposite velocity; the free arc back to 0 mirrors the first. Period 2 t1 + t_contact.
struct Bounce {
  double m, k1, k2, height, gap;
  double At(double t) const {
    const double w1 = std::sqrt(k1 / m), w2 = std::sqrt((k1 + k2) / m);
    const double t1 = std::acos(1.0 - gap / height) / w1;
    const double v1 = height * w1 * std::sin(w1 * t1);
    // gap - x_eq, without the cancellation.
    const double a = k1 * (gap - height) / (k1 + k2), b = v1 / w2;
    const double t_contact = 2.0 * std::atan2(b, a) / w2;
    const double tm = std::fmod(t, 2.0 * t1 + t_contact);
    if (tm < t1) return height * (1.0 - std::cos(w1 * tm));
    if (tm < t1 + t_contact) {
      const double tau = tm - t1;
      return gap + a * (std::cos(w2 * tau) - 1.0) + b * std::sin(w2 * tau);
    }
    return height * (1.0 - std::cos(w1 * (2.0 * t1 + t_contact - tm)));
  }
  int Contacts(double duration) const {
    const double w1 = std::sqrt(k1 / m), w2 = std::sqrt((k1 + k2) / m);
    const double t1 = std::acos(1.0 - gap / height) / w1;
    const double v1 = height * w1 * std::sin(w1 * t1);
    const double t_contact = 2.0 * std::atan2(v1 / w2, k1 * (gap - height) / (k1 + k2)) / w2;
    const double period = 2.0 * t1 + t_contact;
    int n = static_cast<int>(duration / period);
    if (std::fmod(duration, period) > t1) ++n;
    return n;
  }
};

struct Outcome {
  SimulationSummary summary;
  std::vector<std::vector<double>> records;
};

Outcome Simulated(const DynamicModel& model, const Excitation& input, double duration, double rate,
                  const SolverOptions& options) {
  const ChannelDrive drive{&input, 0.0};
  const int outputs[] = {0, 1};
  Outcome run;
  run.summary = Simulate(model, {&drive, 1}, duration, rate, outputs, &run.records, options);
  EXPECT_TRUE(run.summary.ok()) << run.summary.message;
  return run;
}

// Worst |simulated - closed form| over the samples, relative to the input height.
double BounceError(const Bounce& bounce, const std::vector<double>& x, double rate) {
  double worst = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, std::abs(x[i] - bounce.At(static_cast<double>(i) / rate)));
  }
  return worst / bounce.height;
}

void ExpectClosedFormBounce(const Bounce& bounce, double hold_step, double tolerance) {
  OneMass model(bounce.m, bounce.k1, std::make_unique<BumpStop>(10.0, bounce.gap, bounce.k2, 1.0));
  ASSERT_TRUE(IsPiecewiseLinearModel(model));
  testing::TestStep input(bounce.height);
  SolverOptions options;  // kAuto: exact steps with switches
  options.hold_step = hold_step;
  const double duration = 1.0, rate = 1000.0;
  const Outcome run = Simulated(model, input, duration, rate, options);
  EXPECT_EQ(run.summary.method, Method::kExact);
  // Each contact is two switches (in and out); the last may still be open at the end.
  const int contacts = bounce.Contacts(duration);
  EXPECT_GE(run.summary.switches, 2 * contacts - 1);
  EXPECT_LE(run.summary.switches, 2 * contacts);
  EXPECT_GT(contacts, 10);
  EXPECT_LT(BounceError(bounce, run.records[0], rate), tolerance);
}

TEST(PiecewiseExactSteps, MatchTheClosedFormBounceOnASoftStop) {
  // 38 kg on 2e5 N/m (72.5 rad/s), a 1e5 N/m stop 15 mm out, the input a 10 mm step.
  ExpectClosedFormBounce({38.0, 2.0e5, 1.0e5, 0.010, 0.015}, 1e-3, 1e-10);
}

TEST(PiecewiseExactSteps, MatchTheClosedFormBounceOnA3e9StopAtMillisecondSteps) {
  // The stiff case of issue 17: 8.9e3 rad/s in contact, a contact of 0.35 ms inside 1 ms
  // steps. RK4 would need steps of 35 us throughout.
  ExpectClosedFormBounce({38.0, 2.0e5, 3.0e9, 0.010, 0.015}, 1e-3, 1e-10);
}

TEST(PiecewiseExactSteps, FindAGrazeThatEntersAndLeavesTheStopWithinOneStep) {
  // The free arc peaks at 2 H = 20 mm, 2 um beyond the stop: a contact of about 0.1 ms that
  // neither end of a 1 ms step sees.
  const Bounce graze{38.0, 2.0e5, 1.0e7, 0.010, 0.019998};
  ExpectClosedFormBounce(graze, 1e-3, 1e-10);
  // Without the contacts the motion would differ by far more than that tolerance.
  OneMass free(38.0, 2.0e5, std::make_unique<LinearSpring>(0.0));
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i / 1000.0;
    worst = std::max(worst, std::abs(graze.height * (1.0 - std::cos(std::sqrt(2.0e5 / 38.0) * t)) -
                                     graze.At(t)));
  }
  EXPECT_GT(worst / graze.height, 1e-4);
}

TEST(PiecewiseExactSteps, ADamperKneeMatchesAFineRungeKuttaSolution) {
  // A rate switch: damping 2000 N s/m below 0.05 m/s, constant force above, on a sine input.
  OneMass model(38.0, 2.0e5, std::make_unique<VelocityKnee>(2000.0, 0.05), 100.0);
  ASSERT_TRUE(IsPiecewiseLinearModel(model));
  testing::TestSine input(0.01, 30.0);
  SolverOptions exact;
  exact.method = Method::kExact;
  SolverOptions fine;
  fine.method = Method::kRungeKutta4;
  fine.max_step = 2e-7;
  const Outcome a = Simulated(model, input, 0.5, 1000.0, exact);
  const Outcome b = Simulated(model, input, 0.5, 1000.0, fine);
  EXPECT_GT(a.summary.switches, 8);
  // The sine is held as a cubic between 0.5 ms steps (error O(h^4)); RK4's kinks at the knee.
  EXPECT_LT(testing::WorstRelative(a.records[0], b.records[0]), 1e-7);
  EXPECT_LT(testing::WorstRelative(a.records[1], b.records[1]), 1e-7);
}

// A rough road as 24 sines from 0.5 to 30 Hz, amplitudes falling as 1 / f (an ISO 8608-like
// displacement spectrum), phases fixed: rough enough for the 2 cm clearance.
class RoughRoad final : public Excitation {
 public:
  double Displacement(double t) const override {
    double u = 0.0;
    for (int k = 0; k < 24; ++k) u += Amplitude(k) * std::sin(Omega(k) * t + Phase(k));
    return u;
  }
  double Velocity(double t) const override {
    double v = 0.0;
    for (int k = 0; k < 24; ++k) v += Amplitude(k) * Omega(k) * std::cos(Omega(k) * t + Phase(k));
    return v;
  }

 private:
  static double Frequency(int k) { return 0.5 * std::pow(60.0, k / 23.0); }
  static double Omega(int k) { return 6.283185307179586 * Frequency(k); }
  static double Amplitude(int k) { return 0.02 / Frequency(k); }
  static double Phase(int k) { return 2.399963 * k; }
};

TEST(PiecewiseExactSteps, QuarterCarOnItsBumpStopMatchesAnAdaptiveReferenceOnARoughRoad) {
  std::unique_ptr<DynamicModel> model = testing::QuarterCarWithStop(1e6);
  ASSERT_TRUE(IsPiecewiseLinearModel(*model));
  RoughRoad road;
  const ChannelDrive drive{&road, 0.0};
  const int outputs[] = {testing::OutputIndex("quarter_car", "body_acc"),
                         testing::OutputIndex("quarter_car", "susp_travel")};
  SolverOptions exact, reference;
  reference.method = Method::kAdaptive;
  reference.rtol = 1e-12;
  reference.atol = 1e-15;
  reference.implicit_when_stiff = false;
  std::vector<std::vector<double>> a, b;
  const SimulationSummary sa = Simulate(*model, {&drive, 1}, 3.0, 1000.0, outputs, &a, exact);
  const SimulationSummary sb = Simulate(*model, {&drive, 1}, 3.0, 1000.0, outputs, &b, reference);
  ASSERT_TRUE(sa.ok() && sb.ok()) << sa.message << sb.message;
  EXPECT_EQ(sa.method, Method::kExact);
  EXPECT_GT(sa.switches, 4);
  EXPECT_LT(*std::min_element(b[1].begin(), b[1].end()), -0.021) << "the stop must engage";
  EXPECT_LT(testing::WorstRelative(a[0], b[0]), 1e-6);
  EXPECT_LT(testing::WorstRelative(a[1], b[1]), 1e-6);
}

TEST(PiecewiseExactSteps, AreBitIdenticalRunToRun) {
  OneMass model(38.0, 2.0e5, std::make_unique<BumpStop>(10.0, 0.015, 3.0e9, 1.0));
  testing::TestSine input(0.02, 40.0);
  const Outcome a = Simulated(model, input, 0.5, 1000.0, SolverOptions{});
  const Outcome b = Simulated(model, input, 0.5, 1000.0, SolverOptions{});
  EXPECT_GT(a.summary.switches, 0);
  EXPECT_EQ(a.records, b.records);
}

TEST(PiecewiseExactSteps, ArePlannedForStopsOfExponentOneButNotForFitsNorProgressiveStops) {
  OneMass linear_stop(38.0, 2.0e5, std::make_unique<BumpStop>(0.01, 0.01, 1e6, 1.0));
  OneMass progressive(38.0, 2.0e5, std::make_unique<BumpStop>(0.01, 0.01, 1e6, 2.0));
  EXPECT_TRUE(IsPiecewiseLinearModel(linear_stop));
  EXPECT_FALSE(IsPiecewiseLinearModel(progressive));
  SolverOptions automatic, fit;
  fit.method = Method::kFixedStep;
  EXPECT_EQ(PlanSteps(linear_stop, 1.0, 1000.0, automatic).method, Method::kExact);
  EXPECT_EQ(PlanSteps(linear_stop, 1.0, 1000.0, fit).method, Method::kRungeKutta4);
  EXPECT_EQ(PlanSteps(progressive, 1.0, 1000.0, automatic).method, Method::kRungeKutta4);
}

}  // namespace
}  // namespace sprung::sim
