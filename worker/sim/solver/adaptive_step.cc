#include "worker/sim/solver/adaptive_step.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "worker/sim/solver/implicit_step.h"
#include "worker/sim/solver/step_control.h"

namespace sprung::sim {
namespace {

// Dormand-Prince 5(4): nodes, stage weights, the fifth-order weights (row 7, first same as
// last), the error weights b - b_hat, and Shampine's dense-output weights.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                 e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

// DOPRI5's controller: safety 0.9, the step changes by a factor in [0.2, 10], PI exponents
// 0.2 - 0.75 beta and beta = 0.04 (Hairer, Norsett and Wanner, section II.4).
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0, kBeta = 0.04;
constexpr double kAlpha = 0.2 - 0.75 * kBeta;
// Stiffness test: h |lambda| beyond the pair's stability boundary on the real axis.
constexpr double kStiffBoundary = 3.25;
constexpr int kStiffSteps = 15, kNonStiffSteps = 6;
// Hand-overs to implicit steps: worth it when their mean step is this many times the explicit
// step at the hand-over; otherwise the next one waits four times as long, up to this.
constexpr double kWorthwhileGain = 2.0;
constexpr int kMaxHandOverAfter = 1 << 20;

class DormandPrince {
 public:
  DormandPrince(ModelRhs& rhs, const SolverOptions& options)
      : rhs_(rhs),
        options_(options),
        n_(rhs.size()),
        ni_(rhs.num_inputs()),
        y_(rhs.InitialState()),
        y1_(n_),
        tmp_(n_),
        k_(7, std::vector<double>(n_)),
        dense_(5, std::vector<double>(n_)),
        ys_(n_),
        u_(7, std::vector<double>(ni_)),
        ud_(7, std::vector<double>(ni_)),
        us_(ni_),
        uds_(ni_) {}

  // From t = 0, or from *start (handed back by the implicit steps). Returns early with
  // *handed_over set and *hand_over filled when the model is found stiff and implicit steps
  // are allowed.
  SimulationSummary Run(std::int64_t samples, double sample_rate, const SampleSink& sink,
                        const HandOver* start, SimulationSummary summary, HandOver* hand_over,
                        bool* handed_over);
  // Stiff steps in a row before a hand-over (kStiffSteps at first).
  void set_hand_over_after(int steps) { hand_over_after_ = steps; }
  int hand_over_after() const { return hand_over_after_; }

 private:
  // Tries one step of h from t; true when accepted, with the error norm in *err.
  bool TryStep(double t, double h, double* err);
  void PrepareDense(double h);
  void Interpolate(double theta);
  double InitialStep(double h_max);
  double Scale(int i) const {
    return options_.atol + options_.rtol * std::max(std::abs(y_[i]), std::abs(y1_[i]));
  }
  // Estimated h |lambda| from the last two stages, evaluated at the same time (c6 = c7 = 1).
  double StiffnessRatio(double h) const;

  ModelRhs& rhs_;
  const SolverOptions& options_;
  const int n_, ni_;
  int hand_over_after_ = kStiffSteps;
  std::vector<double> y_, y1_, tmp_;
  std::vector<std::vector<double>> k_, dense_;
  std::vector<double> ys_;  // the argument of stage 6, for the stiffness test
  std::vector<std::vector<double>> u_, ud_;  // inputs at the stage times
  std::vector<double> us_, uds_;             // inputs at a sample time
};

bool DormandPrince::TryStep(double t, double h, double* err) {
  const double nodes[7] = {0.0, c2, c3, c4, c5, 1.0, 1.0};
  for (int s = 1; s < 6; ++s) rhs_.Inputs(t + nodes[s] * h, u_[s].data(), ud_[s].data());
  // Stage 7 is at t + h exactly as the next step's start will be.
  rhs_.Inputs(t + h, u_[6].data(), ud_[6].data());
  const double *k1 = k_[0].data(), *k2 = k_[1].data(), *k3 = k_[2].data(), *k4 = k_[3].data(),
               *k5 = k_[4].data(), *k6 = k_[5].data(), *k7 = k_[6].data();
  const double* y = y_.data();
  double* w = tmp_.data();
  for (int i = 0; i < n_; ++i) w[i] = y[i] + h * a21 * k1[i];
  rhs_.Derivative(w, u_[1].data(), ud_[1].data(), k_[1].data());
  for (int i = 0; i < n_; ++i) w[i] = y[i] + h * (a31 * k1[i] + a32 * k2[i]);
  rhs_.Derivative(w, u_[2].data(), ud_[2].data(), k_[2].data());
  for (int i = 0; i < n_; ++i) w[i] = y[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
  rhs_.Derivative(w, u_[3].data(), ud_[3].data(), k_[3].data());
  for (int i = 0; i < n_; ++i) {
    w[i] = y[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
  }
  rhs_.Derivative(w, u_[4].data(), ud_[4].data(), k_[4].data());
  for (int i = 0; i < n_; ++i) {
    ys_[i] = y[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
  }
  rhs_.Derivative(ys_.data(), u_[5].data(), ud_[5].data(), k_[5].data());
  for (int i = 0; i < n_; ++i) {
    y1_[i] = y[i] + h * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
  }
  rhs_.Derivative(y1_.data(), u_[6].data(), ud_[6].data(), k_[6].data());
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double e =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
    const double r = e / Scale(i);
    sum += r * r;
  }
  *err = std::sqrt(sum / n_);
  // A non-finite error (an overflowing trial) is a rejection, not an acceptance.
  return *err <= 1.0;
}

void DormandPrince::PrepareDense(double h) {
  const double *k1 = k_[0].data(), *k3 = k_[2].data(), *k4 = k_[3].data(), *k5 = k_[4].data(),
               *k6 = k_[5].data(), *k7 = k_[6].data();
  for (int i = 0; i < n_; ++i) {
    const double diff = y1_[i] - y_[i];
    const double bspl = h * k1[i] - diff;
    dense_[0][i] = y_[i];
    dense_[1][i] = diff;
    dense_[2][i] = bspl;
    dense_[3][i] = diff - h * k7[i] - bspl;
    dense_[4][i] =
        h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
  }
}

void DormandPrince::Interpolate(double theta) {
  const double theta1 = 1.0 - theta;
  for (int i = 0; i < n_; ++i) {
    tmp_[i] = dense_[0][i] +
              theta * (dense_[1][i] +
                       theta1 * (dense_[2][i] + theta * (dense_[3][i] + theta1 * dense_[4][i])));
  }
}

double DormandPrince::StiffnessRatio(double h) const {
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double dk = k_[6][i] - k_[5][i];
    const double dy = y1_[i] - ys_[i];
    num += dk * dk;
    den += dy * dy;
  }
  return den > 0.0 ? h * std::sqrt(num / den) : 0.0;
}

// Hairer, Norsett and Wanner's starting step (section II.4): the step whose Euler error
// estimate meets the tolerance, from one extra evaluation. Expects k_[0] = f(0, y0).
double DormandPrince::InitialStep(double h_max) {
  double dy = 0.0, df = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double sk = options_.atol + options_.rtol * std::abs(y_[i]);
    dy += (y_[i] / sk) * (y_[i] / sk);
    df += (k_[0][i] / sk) * (k_[0][i] / sk);
  }
  dy = std::sqrt(dy / n_);
  df = std::sqrt(df / n_);
  double h = (dy < 1e-5 || df < 1e-5) ? 1e-6 : 0.01 * dy / df;
  h = std::min(h, h_max);
  for (int i = 0; i < n_; ++i) tmp_[i] = y_[i] + h * k_[0][i];
  rhs_.Inputs(h, u_[1].data(), ud_[1].data());
  rhs_.Derivative(tmp_.data(), u_[1].data(), ud_[1].data(), k_[1].data());
  double d2 = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double sk = options_.atol + options_.rtol * std::abs(y_[i]);
    const double r = (k_[1][i] - k_[0][i]) / sk;
    d2 += r * r;
  }
  d2 = std::sqrt(d2 / n_) / h;
  const double d = std::max(df, d2);
  const double h1 = d <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / d, 0.2);
  return std::min({100.0 * h, h1, h_max});
}

SimulationSummary DormandPrince::Run(std::int64_t samples, double sample_rate,
                                     const SampleSink& sink, const HandOver* start,
                                     SimulationSummary summary, HandOver* hand_over,
                                     bool* handed_over) {
  *handed_over = false;
  const double interval = 1.0 / sample_rate;
  const double t_end = static_cast<double>(samples - 1) * interval;
  const double h_max = options_.adaptive_max_step > 0.0 ? options_.adaptive_max_step : interval;
  double t = 0.0, h = 0.0;
  std::int64_t next = 1;  // the next sample to write
  if (start == nullptr) {
    summary.method = SolverOptions::Method::kAdaptive;
    rhs_.Inputs(0.0, u_[0].data(), ud_[0].data());
    sink(0.0, y_.data(), u_[0].data(), ud_[0].data());
    if (samples < 2) return summary;
    rhs_.Derivative(y_.data(), u_[0].data(), ud_[0].data(), k_[0].data());
    h = InitialStep(h_max);
    summary.smallest_step = h_max;
  } else {
    // Handed back by the implicit steps: their state and next step.
    t = start->t;
    next = start->next_sample;
    y_ = start->y;
    rhs_.Inputs(t, u_[0].data(), ud_[0].data());
    rhs_.Derivative(y_.data(), u_[0].data(), ud_[0].data(), k_[0].data());
    h = std::min(start->h, h_max);
  }
  double err_old = 1e-4;
  bool rejected_last = false;
  int stiff_steps = 0, non_stiff_steps = 0;
  while (t < t_end) {
    bool last = false;
    if (!StepAllowed(options_, "error-controlled", t, t_end, interval, &h, &last, &summary)) {
      return summary;
    }
    double err = 0.0;
    const bool accepted = TryStep(t, h, &err);
    const double fac11 = std::pow(err, kAlpha);
    if (!accepted) {
      ++summary.rejected_steps;
      rejected_last = true;
      const double shrink = std::isfinite(err) ? std::min(1.0 / kMinFactor, fac11 / kSafety)
                                               : 1.0 / kMinFactor;
      h /= shrink;
      continue;
    }
    ++summary.steps;
    summary.smallest_step = std::min(summary.smallest_step, h);
    if (StiffnessRatio(h) > kStiffBoundary) {
      non_stiff_steps = 0;
      if (++stiff_steps >= kStiffSteps) summary.stiff = true;
    } else if (++non_stiff_steps >= kNonStiffSteps) {
      stiff_steps = 0;
    }
    const double t1 = last ? t_end : t + h;
    PrepareDense(h);
    for (; next < samples; ++next) {
      const double ts = static_cast<double>(next) * interval;
      if (ts > t1) break;
      Interpolate(std::min(1.0, (ts - t) / h));
      rhs_.Inputs(ts, us_.data(), uds_.data());
      sink(ts, tmp_.data(), us_.data(), uds_.data());
    }
    y_.swap(y1_);
    k_[0].swap(k_[6]);
    u_[0].swap(u_[6]);
    ud_[0].swap(ud_[6]);
    t = t1;
    if (rhs_.AfterStep(u_[0].data(), ud_[0].data(), y_.data())) {
      rhs_.Derivative(y_.data(), u_[0].data(), ud_[0].data(), k_[0].data());
    }
    if (DivergedAt(rhs_, y_.data(), t, options_, &summary)) return summary;
    double factor = fac11 / std::pow(err_old, kBeta);
    factor = std::clamp(factor / kSafety, 1.0 / kMaxFactor, 1.0 / kMinFactor);
    double h_new = h / factor;
    if (rejected_last) h_new = std::min(h_new, h);
    rejected_last = false;
    err_old = std::max(err, 1e-4);
    h = std::min(h_new, h_max);
    if (stiff_steps >= hand_over_after_ && options_.implicit_when_stiff && t < t_end) {
      // Stability, not accuracy, bounds these steps now: implicit steps from here.
      hand_over->t = t;
      hand_over->y = y_;
      hand_over->next_sample = next;
      hand_over->h = h;
      *handed_over = true;
      return summary;
    }
  }
  summary.step = t_end / static_cast<double>(summary.steps);
  return summary;
}

}  // namespace

SimulationSummary IntegrateAdaptive(ModelRhs& rhs, std::int64_t samples, double sample_rate,
                                    const SolverOptions& options, const SampleSink& sink) {
  DormandPrince explicit_steps(rhs, options);
  SimulationSummary summary;
  HandOver state;
  bool resumed = false, handed = false;
  // Explicit steps, implicit ones while the model is stiff, explicit again when it is not.
  while (true) {
    summary = explicit_steps.Run(samples, sample_rate, sink, resumed ? &state : nullptr,
                                 std::move(summary), &state, &handed);
    if (!handed) return summary;
    const double t_over = state.t, h_over = state.h;
    const std::int64_t implicit_before = summary.implicit_steps;
    summary = IntegrateImplicit(rhs, samples, sample_rate, options, sink, &state,
                                std::move(summary), &state, &handed);
    if (!handed) return summary;
    // A fast mode that is excited (a stiff stop ringing while in contact) is not damped out,
    // so the implicit steps stay as short as the explicit ones were: where they were not at
    // least twice as long, wait four times longer before the next hand-over.
    const std::int64_t taken = summary.implicit_steps - implicit_before;
    const double mean_step =
        (state.t - t_over) / static_cast<double>(std::max<std::int64_t>(1, taken));
    if (mean_step < kWorthwhileGain * h_over) {
      explicit_steps.set_hand_over_after(
          std::min(kMaxHandOverAfter, 4 * explicit_steps.hand_over_after()));
    }
    resumed = true;
  }
}

}  // namespace sprung::sim
