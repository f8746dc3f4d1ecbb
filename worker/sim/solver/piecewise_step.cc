#include "worker/sim/solver/piecewise_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"

namespace sprung::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// |lambda| tau bound of one exact sub-step and of one Taylor piece: the cubic Hermite test of a
// switching variable sees every crossing of a mode this slow, and 20 Taylor terms leave
// 0.5^20 / 20! < 1e-24 of truncation.
constexpr double kPhase = 0.5;
constexpr int kTaylorTerms = 20;

}  // namespace

bool IsPiecewiseLinearModel(const DynamicModel& model) {
  if (model.num_element_states() > 0) return false;
  bool breaks = false;
  for (const ModelConnection& c : model.connections()) {
    for (int e = 0; e < c.forces.num_elements(); ++e) {
      const std::optional<PiecewiseAffine> p = c.forces.element(e).Pieces();
      if (!p) return false;
      breaks = breaks || !p->breaks.empty();
    }
  }
  return breaks;
}

// An element with breaks, on its connection.
struct PiecewiseStepper::Switch {
  PiecewiseAffine pieces;
  int connection = 0;
  Eigen::VectorXd a, b;  // the connection's DOF and input coefficients
  bool rate() const { return pieces.axis == PiecewiseAffine::Axis::kRate; }
  // A piece's ends, widened by a hysteresis of 1e-13 + 1e-12 |break| (m or m/s): a motion
  // that touches a break tangentially would otherwise cross it back and forth on rounding noise
  // (about 1e-17) without end. The force is continuous at the break, so switching that much
  // later changes it by k times the band (3e-4 N for a 3e9 N/m stop).
  double Lower(int piece) const {
    return piece == 0 ? -kInf : Widen(pieces.breaks[piece - 1], -1.0);
  }
  double Upper(int piece) const {
    return piece == static_cast<int>(pieces.breaks.size()) ? kInf
                                                           : Widen(pieces.breaks[piece], 1.0);
  }
  static double Widen(double b, double side) { return b + side * (1e-13 + 1e-12 * std::abs(b)); }
};

// The linear system of one combination of pieces.
struct PiecewiseStepper::Regime {
  std::unique_ptr<LinearStepper> sub;  // the exact step of h / substeps
  int substeps = 1;
  double rate = 0.0;  // |lambda| max of a
  Eigen::MatrixXd a;  // z' = a z + bu u + bd u' + f
  Eigen::MatrixXd bu, bd;
  Eigen::VectorXd f;
  Eigen::MatrixXd taylor;  // scratch: z^(k)(t) / k!, one column per term
  int terms = 0;           // the expansion's highest power
};

// The step's input: u(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3 per channel, the cubic Hermite
// polynomial through (u0, ud0) at 0 and (u1, ud1) at h.
struct PiecewiseStepper::Hold {
  std::vector<double> c0, c1, c2, c3;
  void Set(const double* u0, const double* ud0, const double* u1, const double* ud1, double h) {
    for (size_t j = 0; j < c0.size(); ++j) {
      const double du = u1[j] - u0[j];
      c0[j] = u0[j];
      c1[j] = ud0[j];
      c2[j] = 3.0 * du / (h * h) - (2.0 * ud0[j] + ud1[j]) / h;
      c3[j] = -2.0 * du / (h * h * h) + (ud0[j] + ud1[j]) / (h * h);
    }
  }
  // Derivative k (0..3) of channel j at tau; 0 beyond.
  double At(int j, int k, double tau) const {
    switch (k) {
      case 0:
        return c0[j] + tau * (c1[j] + tau * (c2[j] + tau * c3[j]));
      case 1:
        return c1[j] + tau * (2.0 * c2[j] + 3.0 * tau * c3[j]);
      case 2:
        return 2.0 * c2[j] + 6.0 * tau * c3[j];
      case 3:
        return 6.0 * c3[j];
      default:
        return 0.0;
    }
  }
};

PiecewiseStepper::PiecewiseStepper(const DynamicModel& model, double h)
    : model_(model), h_(h), n_(model.num_dofs()), ni_(model.num_inputs()) {
  SPRUNG_CHECK(h > 0.0);
  for (int c = 0; c < static_cast<int>(model.connections().size()); ++c) {
    const ModelConnection& mc = model.connections()[c];
    for (int e = 0; e < mc.forces.num_elements(); ++e) {
      std::optional<PiecewiseAffine> p = mc.forces.element(e).Pieces();
      SPRUNG_CHECK(p.has_value());
      if (p->breaks.empty()) continue;
      Switch s;
      s.pieces = std::move(*p);
      s.connection = c;
      s.a = Eigen::Map<const Eigen::VectorXd>(mc.dof.data(), n_);
      s.b = Eigen::Map<const Eigen::VectorXd>(mc.input.data(), ni_);
      switches_list_.push_back(std::move(s));
    }
  }
  pieces_.assign(switches_list_.size(), 0);
  za_.resize(2 * n_);
  zb_.resize(2 * n_);
  zc_.resize(2 * n_);
  start_values_.assign(2 * switches_list_.size(), 0.0);
  last_u_.assign(2 * static_cast<size_t>(ni_), 0.0);
  end_values_.assign(2 * switches_list_.size(), 0.0);
  hold_ = std::make_unique<Hold>();
  for (auto* c : {&hold_->c0, &hold_->c1, &hold_->c2, &hold_->c3}) c->assign(ni_, 0.0);
  sub_u_.assign(4 * static_cast<size_t>(ni_), 0.0);
}

PiecewiseStepper::~PiecewiseStepper() = default;

PiecewiseStepper::Regime& PiecewiseStepper::Current() {
  std::unique_ptr<Regime>& slot = regimes_[pieces_];
  if (slot) return *slot;
  slot = std::make_unique<Regime>();
  Regime& r = *slot;
  // Each connection's force in these pieces: k x + c v + f, summed over its elements.
  const int nc = static_cast<int>(model_.connections().size());
  std::vector<AffinePiece> sum(nc);
  for (int c = 0; c < nc; ++c) {
    const Connection& forces = model_.connections()[c].forces;
    for (int e = 0; e < forces.num_elements(); ++e) {
      const std::optional<PiecewiseAffine> p = forces.element(e).Pieces();
      if (!p->breaks.empty()) continue;  // a switch: added below in its current piece
      sum[c].stiffness += p->pieces[0].stiffness;
      sum[c].damping += p->pieces[0].damping;
      sum[c].offset += p->pieces[0].offset;
    }
  }
  for (size_t i = 0; i < switches_list_.size(); ++i) {
    const Switch& s = switches_list_[i];
    const AffinePiece& piece = s.pieces.pieces[pieces_[i]];
    sum[s.connection].stiffness += piece.stiffness;
    sum[s.connection].damping += piece.damping;
    sum[s.connection].offset += piece.offset;
  }
  LinearSystem system{Eigen::MatrixXd::Zero(n_, n_), Eigen::MatrixXd::Zero(n_, n_),
                      Eigen::MatrixXd::Zero(n_, ni_), Eigen::MatrixXd::Zero(n_, ni_),
                      Eigen::VectorXd::Zero(n_)};
  for (int c = 0; c < nc; ++c) {
    const ModelConnection& mc = model_.connections()[c];
    const Eigen::Map<const Eigen::VectorXd> a(mc.dof.data(), n_);
    const Eigen::Map<const Eigen::VectorXd> b(mc.input.data(), ni_);
    system.stiffness.noalias() += sum[c].stiffness * a * a.transpose();
    system.damping.noalias() += sum[c].damping * a * a.transpose();
    system.input_stiffness.noalias() += sum[c].stiffness * a * b.transpose();
    system.input_damping.noalias() += sum[c].damping * a * b.transpose();
    system.constant_force -= sum[c].offset * a;  // Q = -sum_c a_c F_c
  }
  const Eigen::MatrixXd& minv = model_.inverse_mass();
  r.a = Eigen::MatrixXd::Zero(2 * n_, 2 * n_);
  r.a.topRightCorner(n_, n_).setIdentity();
  r.a.bottomLeftCorner(n_, n_) = -minv * system.stiffness;
  r.a.bottomRightCorner(n_, n_) = -minv * system.damping;
  r.bu = Eigen::MatrixXd::Zero(2 * n_, ni_);
  r.bd = Eigen::MatrixXd::Zero(2 * n_, ni_);
  r.bu.bottomRows(n_) = -minv * system.input_stiffness;
  r.bd.bottomRows(n_) = -minv * system.input_damping;
  r.f = Eigen::VectorXd::Zero(2 * n_);
  r.f.bottomRows(n_) = minv * system.constant_force;
  r.rate = Eigen::EigenSolver<Eigen::MatrixXd>(r.a, false).eigenvalues().cwiseAbs().maxCoeff();
  if (!std::isfinite(r.rate)) r.rate = 0.0;
  r.substeps = static_cast<int>(std::min(1.0e6, std::max(1.0, std::ceil(r.rate * h_ / kPhase))));
  r.sub = std::make_unique<LinearStepper>(minv, system, h_ / r.substeps);
  r.taylor.resize(2 * n_, kTaylorTerms + 1);
  return r;
}

void PiecewiseStepper::Value(int i, const Regime& r, const Eigen::VectorXd& z, double tau,
                             double* s, double* sd) const {
  const Switch& sw = switches_list_[i];
  const Eigen::Ref<const Eigen::VectorXd> qd = z.tail(n_);
  double input = 0.0, input_rate = 0.0;
  const int k = sw.rate() ? 1 : 0;
  for (int j = 0; j < ni_; ++j) {
    if (sw.b[j] == 0.0) continue;
    input += sw.b[j] * hold_->At(j, k, tau);
    input_rate += sw.b[j] * hold_->At(j, k + 1, tau);
  }
  if (!sw.rate()) {
    double x = input, v = input_rate;
    for (int row = 0; row < n_; ++row) {
      x += sw.a[row] * z[row];
      v += sw.a[row] * z[n_ + row];
    }
    *s = x;
    *sd = v;
    return;
  }
  // s' = a q'' + b u'', q'' from the regime's equations.
  double acc = 0.0;
  for (int row = 0; row < n_; ++row) {
    if (sw.a[row] == 0.0) continue;
    double qdd = r.a.row(n_ + row).dot(z) + r.f[n_ + row];
    for (int j = 0; j < ni_; ++j) {
      qdd += r.bu(n_ + row, j) * hold_->At(j, 0, tau) + r.bd(n_ + row, j) * hold_->At(j, 1, tau);
    }
    acc += sw.a[row] * qdd;
  }
  *s = sw.a.dot(qd) + input;
  *sd = acc + input_rate;
}

void PiecewiseStepper::Expand(Regime& r, const Eigen::VectorXd& za, double ta, double span) const {
  // As few terms as leave (|lambda| span)^K / K! below 1e-18.
  const double x = r.rate * span;
  int terms = 1;
  for (double term = x; terms < kTaylorTerms && term > 1e-18; term *= x / (terms + 1)) ++terms;
  r.terms = terms;
  // e_{k+1} = (A e_k + (Bu u^(k) + Bd u^(k+1)) / k! + [k == 0] f) / (k + 1), e_0 = z(ta).
  const int size = 2 * n_;
  double* e = r.taylor.data();
  const double* a = r.a.data();  // column-major
  for (int i = 0; i < size; ++i) e[i] = za[i];
  double factorial = 1.0;  // k!
  for (int k = 0; k < terms; ++k) {
    const double* ek = e + k * size;
    double* next = e + (k + 1) * size;
    for (int i = 0; i < size; ++i) next[i] = k == 0 ? r.f[i] : 0.0;
    for (int j = 0; j < size; ++j) {
      const double w = ek[j];
      if (w == 0.0) continue;
      for (int i = 0; i < size; ++i) next[i] += a[j * size + i] * w;
    }
    if (k <= 3) {
      for (int j = 0; j < ni_; ++j) {
        const double u = hold_->At(j, k, ta) / factorial, ud = hold_->At(j, k + 1, ta) / factorial;
        for (int i = n_; i < size; ++i) next[i] += r.bu(i, j) * u + r.bd(i, j) * ud;
      }
    }
    const double scale = 1.0 / static_cast<double>(k + 1);
    for (int i = 0; i < size; ++i) next[i] *= scale;
    factorial *= static_cast<double>(k + 1);
  }
}

void PiecewiseStepper::Evaluate(const Regime& r, double dt, Eigen::VectorXd* out) const {
  const int size = 2 * n_;
  const double* e = r.taylor.data();
  double* o = out->data();
  for (int i = 0; i < size; ++i) o[i] = e[r.terms * size + i];
  for (int k = r.terms - 1; k >= 0; --k) {
    for (int i = 0; i < size; ++i) o[i] = o[i] * dt + e[k * size + i];
  }
}

bool PiecewiseStepper::FindCrossing(Regime& r, const Eigen::VectorXd& za, double ta,
                                    const Eigen::VectorXd& zb, double tb, bool expanded,
                                    Crossing* found) {
  bool any = false;
  const double width = tb - ta;
  for (int i = 0; i < static_cast<int>(switches_list_.size()); ++i) {
    const Switch& sw = switches_list_[i];
    const double lower = sw.Lower(pieces_[i]), upper = sw.Upper(pieces_[i]);
    double sa, sda, sb, sdb;
    if (start_known_) {
      sa = start_values_[2 * i];
      sda = start_values_[2 * i + 1];
    } else {
      Value(i, r, za, ta, &sa, &sda);
    }
    Value(i, r, zb, tb, &sb, &sdb);
    end_values_[2 * i] = sb;
    end_values_[2 * i + 1] = sdb;
    int direction = sb > upper ? 1 : sb < lower ? -1 : 0;
    double hi = tb;
    if (direction == 0) {
      // A graze: the cubic Hermite polynomial of s over [ta, tb] leaves the piece between the
      // ends. Its extrema are the roots of p1 + 2 p2 x + 3 p3 x^2 in (0, 1).
      const double p1 = width * sda;
      const double p2 = 3.0 * (sb - sa) - width * (2.0 * sda + sdb);
      const double p3 = 2.0 * (sa - sb) + width * (sda + sdb);
      double roots[2];
      int count = 0;
      if (std::abs(p3) > 1e-300) {
        const double disc = p2 * p2 - 3.0 * p3 * p1;
        if (disc >= 0.0) {
          const double sq = std::sqrt(disc);
          roots[count++] = (-p2 - sq) / (3.0 * p3);
          roots[count++] = (-p2 + sq) / (3.0 * p3);
        }
      } else if (std::abs(p2) > 1e-300) {
        roots[count++] = -p1 / (2.0 * p2);
      }
      double first = 2.0;
      for (int k = 0; k < count; ++k) {
        const double x = roots[k];
        if (!(x > 0.0 && x < 1.0)) continue;
        const double value = sa + x * (p1 + x * (p2 + x * p3));
        if ((value > upper || value < lower) && x < first) {
          first = x;
          direction = value > upper ? 1 : -1;
        }
      }
      if (direction == 0) continue;
      // Confirmed on the exact motion, or a false alarm of the cubic.
      if (!expanded) {
        Expand(r, za, ta, width);
        expanded = true;
      }
      hi = ta + first * width;
      Evaluate(r, hi - ta, &zc_);
      double s, sd;
      Value(i, r, zc_, hi, &s, &sd);
      if (!(direction > 0 ? s > upper : s < lower)) continue;
    }
    if (!expanded) {
      Expand(r, za, ta, width);
      expanded = true;
    }
    const double tau = Locate(r, i, direction, ta, hi);
    if (!any || tau < found->time) *found = {i, direction, tau};
    any = true;
  }
  return any;
}

double PiecewiseStepper::Locate(const Regime& r, int i, int direction, double ta, double hi) {
  const Switch& sw = switches_list_[i];
  const double level = direction > 0 ? sw.Upper(pieces_[i]) : sw.Lower(pieces_[i]);
  // g > 0 beyond the break, and its rate.
  auto g = [&](double t, double* rate) {
    Evaluate(r, t - ta, &zc_);
    double s, sd;
    Value(i, r, zc_, t, &s, &sd);
    *rate = direction > 0 ? sd : -sd;
    return direction > 0 ? s - level : level - s;
  };
  double rate;
  double lo = ta, glo = g(lo, &rate), ghi = g(hi, &rate);
  if (glo >= 0.0) return lo;
  // Newton on the exact g' inside the bracket [lo, hi] (g(lo) <= 0 < g(hi)), a secant step
  // where Newton would leave it, a bisection where the bracket stops shrinking.
  const double tolerance = 1e-14 * h_;
  double t = (lo * ghi - hi * glo) / (ghi - glo);
  for (int it = 0; it < 100 && hi - lo > tolerance; ++it) {
    if (!(t > lo && t < hi) || (it % 8 == 7)) t = 0.5 * (lo + hi);
    const double width = hi - lo;
    const double gt = g(t, &rate);
    if (gt > 0.0) {
      hi = t;
      ghi = gt;
    } else {
      lo = t;
      glo = gt;
    }
    double next = rate != 0.0 ? t - gt / rate : lo - 1.0;
    if (!(next > lo && next < hi)) next = (lo * ghi - hi * glo) / (ghi - glo);
    if (std::abs(next - t) <= tolerance) {
      // Converged: step just beyond the root, to the side where g > 0.
      const double beyond = std::min(hi, std::max(next, t) + tolerance);
      if (beyond < hi && g(beyond, &rate) > 0.0) return beyond;
      lo = std::max(lo, std::min(next, t));
      if (hi - width == lo) break;
    }
    t = next;
  }
  return hi;
}

void PiecewiseStepper::ChoosePieces(const Eigen::VectorXd& z) {
  // The first regime's accelerations are not known yet: the piece holding s, the lower one at a
  // break. A wrong choice there is a crossing at the step's start, found by the first step.
  for (int i = 0; i < static_cast<int>(switches_list_.size()); ++i) {
    const Switch& sw = switches_list_[i];
    const int k = sw.rate() ? 1 : 0;
    double s = sw.a.dot(sw.rate() ? z.tail(n_) : z.head(n_));
    for (int j = 0; j < ni_; ++j) s += sw.b[j] * hold_->At(j, k, 0.0);
    const std::vector<double>& breaks = sw.pieces.breaks;
    pieces_[i] =
        static_cast<int>(std::lower_bound(breaks.begin(), breaks.end(), s) - breaks.begin());
  }
  chosen_ = true;
}

bool PiecewiseStepper::Switched(const Crossing& c, int* budget, std::string* why) {
  pieces_[c.which] += c.direction;
  ++switches_;
  if (--*budget >= 0) return true;
  *why = absl::StrFormat(
      "a step of %.3g s needed more than %d switches of %s between its pieces (it sticks to a "
      "break)",
      h_, kMaxSwitchesPerStep,
      model_.connections()[switches_list_[c.which].connection].forces.name());
  return false;
}

bool PiecewiseStepper::Step(const double* u0, const double* ud0, const double* u1,
                            const double* ud1, double* z, std::string* why) {
  hold_->Set(u0, ud0, u1, ud1, h_);
  Eigen::Map<Eigen::VectorXd> state(z, 2 * n_);
  za_ = state;
  if (!chosen_) ChoosePieces(za_);
  int budget = kMaxSwitchesPerStep;
  double* ua = sub_u_.data();
  double* uda = ua + ni_;
  double* ub = uda + ni_;
  double* udb = ub + ni_;
  // Sub-step k of the current regime spans [k h / m, (k + 1) h / m]. On that grid a sub-step
  // is one exact product; from a switch to the next grid point, a Taylor piece.
  // The last step's end values hold at this start unless an input jumped in between.
  start_known_ = start_known_ && std::equal(u0, u0 + ni_, last_u_.begin()) &&
                 std::equal(ud0, ud0 + ni_, last_u_.begin() + ni_);
  std::copy(u1, u1 + ni_, last_u_.begin());
  std::copy(ud1, ud1 + ni_, last_u_.begin() + ni_);
  double t = 0.0;
  int k = 0;  // the sub-step that starts at or contains t
  bool on_grid = true;
  while (t < h_) {
    Regime& r = Current();
    const int m = r.substeps;
    const double delta = h_ / m;
    if (!on_grid) k = std::min(m - 1, static_cast<int>(t / delta));
    const double tb = k + 1 == m ? h_ : (k + 1) * delta;
    if (on_grid) {
      for (int j = 0; j < ni_; ++j) {
        ua[j] = k == 0 ? u0[j] : hold_->At(j, 0, t);
        uda[j] = k == 0 ? ud0[j] : hold_->At(j, 1, t);
        ub[j] = k + 1 == m ? u1[j] : hold_->At(j, 0, tb);
        udb[j] = k + 1 == m ? ud1[j] : hold_->At(j, 1, tb);
      }
      zb_ = za_;
      r.sub->Step(ua, uda, ub, udb, zb_.data());
    } else {
      Expand(r, za_, t, tb - t);
      Evaluate(r, tb - t, &zb_);
    }
    Crossing c;
    if (FindCrossing(r, za_, t, zb_, tb, !on_grid, &c)) {
      Evaluate(r, c.time - t, &zc_);
      za_ = zc_;
      t = c.time;
      on_grid = false;
      start_known_ = false;
      if (!Switched(c, &budget, why)) return false;
      continue;
    }
    // The end's switching values are the next sub-step's start values (same regime).
    std::swap(start_values_, end_values_);
    start_known_ = true;
    za_ = zb_;
    t = tb;
    ++k;
    on_grid = true;
  }
  state = za_;
  return true;
}

}  // namespace sprung::sim
