#include "worker/sim/solver/implicit_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "Eigen/Dense"
#include "worker/sim/solver/step_control.h"

namespace sprung::sim {
namespace {

// ROS34PW2 in the standard Rosenbrock form (Hairer and Wanner, "Solving Ordinary Differential
// Equations II", section IV.7): (I - gamma h J) k_i = h f(t + a_i h, y + sum_j a_ij k_j)
// + h J sum_j g_ij k_j, y1 = y + sum b_i k_i. Coefficients from Rang and Angermann (2005),
// table for ROS34PW2. They meet the four order-3 conditions (b) and the order-2 ones (b hat),
// and R(z) -> 0 as z -> -inf (L-stability), as checked numerically when they were typed in.
constexpr double kGamma = 0.435866521508459;
constexpr double a21 = 0.87173304301691801;
constexpr double a31 = 0.84457060015369423, a32 = -0.11299064236484185;
constexpr double a43 = 1.0;  // a41 = a42 = 0: stiffly accurate
constexpr double g21 = -0.87173304301691801;
constexpr double g31 = -0.90338057013044082, g32 = 0.054180672388095326;
constexpr double g41 = 0.24212380706095346, g42 = -1.2232505839045147,
                 g43 = 0.54526025533510214;
constexpr double b1 = 0.24212380706095346, b2 = -1.2232505839045147, b3 = 1.5452602553351020,
                 b4 = 0.435866521508459;
constexpr double e1 = b1 - 0.37810903145819369, e2 = b2 + 0.096042292212423178, e3 = b3 - 0.5,
                 e4 = b4 - 0.2179332607542295;
constexpr double c2 = a21, c3 = a31 + a32, c4 = a43;

// Step control: as DOPRI5's, with the exponent of the embedded order 2.
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 6.0;
// Hand-back test: the explicit method's stability boundary on the real axis (DOPRI5's
// stiffness test uses the same), met for this many accepted steps in a row.
constexpr double kExplicitBoundary = 3.25;
constexpr int kSoftSteps = 6;

class Rosenbrock {
 public:
  Rosenbrock(ModelRhs& rhs, const SolverOptions& options)
      : rhs_(rhs),
        options_(options),
        n_(rhs.size()),
        ni_(rhs.num_inputs()),
        y_(n_),
        y1_(n_),
        w_(n_),
        f0_(n_),
        f1_(n_),
        fs_(n_),
        sum_(n_),
        k_(4, Eigen::VectorXd(n_)),
        jac_(n_, n_),
        power_(Eigen::VectorXd::Ones(n_) / std::sqrt(static_cast<double>(n_))),
        power_next_(n_),
        u_(ni_),
        ud_(ni_),
        us_(ni_),
        uds_(ni_) {}

  SimulationSummary Run(std::int64_t samples, double sample_rate, const SampleSink& sink,
                        const HandOver* start, SimulationSummary summary, HandOver* hand_back,
                        bool* handed_back);

 private:
  // f at (t, y) into out, inputs at t.
  void F(double t, const Eigen::VectorXd& y, Eigen::VectorXd* out) {
    rhs_.Inputs(t, u_.data(), ud_.data());
    rhs_.Derivative(y.data(), u_.data(), ud_.data(), out->data());
  }
  // Forward-difference Jacobian at (t, y_), f0_ = f(t, y_).
  void Jacobian(double t);
  // Tries a step of h from t; true when accepted, with the error norm in *err.
  bool TryStep(double t, double h, double* err);
  double InitialStep(double h_max) const;
  // The spectral radius of jac_, estimated by a few power iterations from the last estimate's
  // vector (a lower bound that settles on the dominant |lambda| over the steps).
  double SpectralRadius();

  ModelRhs& rhs_;
  const SolverOptions& options_;
  const int n_, ni_;
  Eigen::VectorXd y_, y1_, w_, f0_, f1_, fs_, sum_;
  std::vector<Eigen::VectorXd> k_;
  Eigen::MatrixXd jac_;
  Eigen::VectorXd power_, power_next_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<double> u_, ud_, us_, uds_;
};

void Rosenbrock::Jacobian(double t) {
  rhs_.Inputs(t, u_.data(), ud_.data());
  constexpr double kRoot = 1.4901161193847656e-08;  // sqrt of the double epsilon
  for (int j = 0; j < n_; ++j) {
    const double saved = y_[j];
    // The increment as represented, so that the quotient's denominator is exact.
    const double step = (saved + kRoot * std::max(std::abs(saved), 1e-5)) - saved;
    y_[j] = saved + step;
    rhs_.Derivative(y_.data(), u_.data(), ud_.data(), fs_.data());
    y_[j] = saved;
    jac_.col(j) = (fs_ - f0_) / step;
  }
}

bool Rosenbrock::TryStep(double t, double h, double* err) {
  lu_.compute(Eigen::MatrixXd::Identity(n_, n_) - (kGamma * h) * jac_);
  Eigen::VectorXd& k1 = k_[0];
  Eigen::VectorXd& k2 = k_[1];
  Eigen::VectorXd& k3 = k_[2];
  Eigen::VectorXd& k4 = k_[3];
  // Each stage: fs_ = h (f(stage) + J sum_j g_ij k_j), then k_i = W^-1 fs_.
  auto stage = [&](Eigen::VectorXd& k) {
    fs_.noalias() += jac_ * sum_;
    fs_ *= h;
    k = lu_.solve(fs_);
  };
  fs_ = f0_;
  sum_.setZero();
  stage(k1);
  w_ = y_ + a21 * k1;
  F(t + c2 * h, w_, &fs_);
  sum_ = g21 * k1;
  stage(k2);
  w_ = y_ + a31 * k1 + a32 * k2;
  F(t + c3 * h, w_, &fs_);
  sum_ = g31 * k1 + g32 * k2;
  stage(k3);
  w_ = y_ + a43 * k3;
  F(t + c4 * h, w_, &fs_);
  sum_ = g41 * k1 + g42 * k2 + g43 * k3;
  stage(k4);
  y1_ = y_ + b1 * k1 + b2 * k2 + b3 * k3 + b4 * k4;
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double e = e1 * k1[i] + e2 * k2[i] + e3 * k3[i] + e4 * k4[i];
    const double scale =
        options_.atol + options_.rtol * std::max(std::abs(y_[i]), std::abs(y1_[i]));
    sum += (e / scale) * (e / scale);
  }
  *err = std::sqrt(sum / n_);
  return *err <= 1.0;  // a non-finite error is a rejection
}

// The step whose explicit Euler error estimate meets the tolerance (as the adaptive method's
// first guess, without its second evaluation).
double Rosenbrock::InitialStep(double h_max) const {
  double dy = 0.0, df = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double sk = options_.atol + options_.rtol * std::abs(y_[i]);
    dy += (y_[i] / sk) * (y_[i] / sk);
    df += (f0_[i] / sk) * (f0_[i] / sk);
  }
  dy = std::sqrt(dy / n_);
  df = std::sqrt(df / n_);
  const double h = (dy < 1e-5 || df < 1e-5) ? 1e-6 : 0.01 * dy / df;
  return std::min(h, h_max);
}

double Rosenbrock::SpectralRadius() {
  double radius = 0.0;
  for (int i = 0; i < 5; ++i) {
    power_next_.noalias() = jac_ * power_;
    radius = power_next_.norm();
    if (!(radius > 0.0) || !std::isfinite(radius)) {
      power_.setOnes();
      power_ /= std::sqrt(static_cast<double>(n_));
      return std::isfinite(radius) ? 0.0 : radius;
    }
    power_ = power_next_ / radius;
  }
  return radius;
}

SimulationSummary Rosenbrock::Run(std::int64_t samples, double sample_rate,
                                  const SampleSink& sink, const HandOver* start,
                                  SimulationSummary summary, HandOver* hand_back,
                                  bool* handed_back) {
  const double interval = 1.0 / sample_rate;
  const double t_end = static_cast<double>(samples - 1) * interval;
  const double h_max = options_.adaptive_max_step > 0.0 ? options_.adaptive_max_step : interval;
  double t = 0.0;
  std::int64_t next = 1;
  if (start != nullptr) {
    t = start->t;
    next = start->next_sample;
    y_ = Eigen::Map<const Eigen::VectorXd>(start->y.data(), n_);
  } else {
    const std::vector<double> y0 = rhs_.InitialState();
    y_ = Eigen::Map<const Eigen::VectorXd>(y0.data(), n_);
    rhs_.Inputs(0.0, u_.data(), ud_.data());
    sink(0.0, y_.data(), u_.data(), ud_.data());
    summary.method = SolverOptions::Method::kImplicit;
    summary.smallest_step = h_max;
  }
  if (samples < 2 || t >= t_end) return summary;
  F(t, y_, &f0_);
  double h = start != nullptr && start->h > 0.0 ? std::min(start->h, h_max) : InitialStep(h_max);
  bool jacobian_current = false;
  const std::int64_t steps_before = summary.steps;
  int soft_steps = 0;
  double radius = 0.0;  // of the Jacobian of the step just taken
  while (t < t_end) {
    bool last = false;
    if (!StepAllowed(options_, "implicit", t, t_end, interval, &h, &last, &summary)) return summary;
    // A rejected step is retried with the same Jacobian (same t and y), only a new LU.
    if (!jacobian_current) {
      Jacobian(t);
      if (hand_back != nullptr) radius = SpectralRadius();
    }
    jacobian_current = true;
    double err = 0.0;
    const bool accepted = TryStep(t, h, &err);
    const double factor =
        std::isfinite(err) && err > 0.0
            ? std::clamp(kSafety * std::pow(err, -1.0 / 3.0), kMinFactor, kMaxFactor)
            : (std::isfinite(err) ? kMaxFactor : kMinFactor);
    if (!accepted) {
      ++summary.rejected_steps;
      h *= std::min(factor, 1.0);
      continue;
    }
    ++summary.steps;
    summary.smallest_step = std::min(summary.smallest_step, h);
    const double t1 = last ? t_end : t + h;
    F(t1, y1_, &f1_);
    // Samples in (t, t1] from the cubic Hermite through (y, f0) and (y1, f1).
    for (; next < samples; ++next) {
      const double ts = static_cast<double>(next) * interval;
      if (ts > t1) break;
      const double s = std::min(1.0, (ts - t) / h);
      const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s),
                   h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
      w_ = h00 * y_ + (h10 * h) * f0_ + h01 * y1_ + (h11 * h) * f1_;
      rhs_.Inputs(ts, us_.data(), uds_.data());
      sink(ts, w_.data(), us_.data(), uds_.data());
    }
    y_.swap(y1_);
    f0_.swap(f1_);
    t = t1;
    rhs_.Inputs(t, u_.data(), ud_.data());
    if (rhs_.AfterStep(u_.data(), ud_.data(), y_.data())) F(t, y_, &f0_);
    if (DivergedAt(rhs_, y_.data(), t, options_, &summary)) return summary;
    jacobian_current = false;
    const double h_taken = h;
    h = std::min(h * factor, h_max);
    // Soft again (an explicit step of this size would be stable): back to explicit steps.
    soft_steps = radius * h_taken <= kExplicitBoundary ? soft_steps + 1 : 0;
    if (hand_back != nullptr && soft_steps >= kSoftSteps && t < t_end) {
      summary.implicit_steps += summary.steps - steps_before;
      hand_back->t = t;
      hand_back->y.assign(y_.data(), y_.data() + n_);
      hand_back->next_sample = next;
      hand_back->h = h;
      *handed_back = true;
      return summary;
    }
  }
  summary.implicit_steps += summary.steps - steps_before;
  summary.step = t_end / static_cast<double>(std::max<std::int64_t>(1, summary.steps));
  return summary;
}

}  // namespace

SimulationSummary IntegrateImplicit(ModelRhs& rhs, std::int64_t samples, double sample_rate,
                                    const SolverOptions& options, const SampleSink& sink,
                                    const HandOver* start, SimulationSummary summary,
                                    HandOver* hand_back, bool* handed_back) {
  if (handed_back != nullptr) *handed_back = false;
  return Rosenbrock(rhs, options)
      .Run(samples, sample_rate, sink, start, std::move(summary), hand_back, handed_back);
}

}  // namespace sprung::sim
