// End-of-travel, clearance and knee terms of the identification library
// (coordinator/identification/effects.h). Each adds to a connection's linear spring and damper
// without replacing them, so the fitted base rates keep their meaning. Memoryless; immutable;
// thread-safe. Sign conventions of element.h: x extension, F tension.
//
//   rebound_stop      extension stop F = +f_ref ((x - gap) / delta_ref)^p for x > gap, the
//                     mirror of reference_stop (identification_elements.h).
//   travel_stops      a compression stop beyond -gap_compression and a rebound stop beyond
//                     gap_extension, each with its own force level and progression, one
//                     reference overlap.
//   free_play         F = -k clamp(x, -b, b): with a parallel spring of rate k, that spring
//                     carries nothing within +-b and k (x -+ b) beyond (a dead band).
//   velocity_knee     F = d clamp(v, -v_knee, v_knee): damping d added below the knee. With
//                     the connection's damper c, the damper has slope c + d up to v_knee and c
//                     above it (d > 0: blow-off valves, a digressive damper; d < 0:
//                     progressive).
//   polytropic_spring a gas column of height h (volume over effective area) at the static
//                     pressure, compressed polytropically with index kappa:
//                     F = -(k h / kappa) [(1 + x / h)^-kappa - 1] - (1 - tangent) k x,
//                     k the tangent rate at x = 0 (kappa p A / h). tangent = 1 is the whole
//                     law; tangent = 0 only its excess over the tangent, how the library adds
//                     it beside a fitted linear spring. The volume is held above 5 % of its
//                     static value (x >= -0.95 h) so that a wild trial point stays finite.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_TRAVEL_ELEMENTS_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_TRAVEL_ELEMENTS_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "worker/sim/elements/element.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/elements/stop_pieces.h"

namespace sprung::sim {

// Magnitude of a progressive stop's force at `overlap` >= 0 beyond its gap.
inline double StopForce(double overlap, double f_ref, double delta_ref, double exponent) {
  return f_ref * std::pow(overlap / delta_ref, exponent);
}

class ReboundStop final : public ForceElement {
 public:
  // REQUIRES: delta_ref > 0, exponent >= 1.
  ReboundStop(double gap, double f_ref, double delta_ref, double exponent)
      : gap_(gap), f_ref_(f_ref), delta_ref_(delta_ref), p_(exponent) {}
  double Force(double x, double v, const double* state) const override {
    return x > gap_ ? StopForce(x - gap_, f_ref_, delta_ref_, p_) : 0.0;
  }
  Linearisation Linearise() const override { return {0.0, 0.0}; }
  std::optional<PiecewiseAffine> Pieces() const override {
    if (p_ != 1.0) return std::nullopt;
    return LinearStopPieces(0.0, 0.0, gap_, f_ref_ / delta_ref_);
  }

 private:
  double gap_, f_ref_, delta_ref_, p_;
};

class TravelStops final : public ForceElement {
 public:
  struct Side {
    double gap = 0.0;
    double f_ref = 0.0;
    double exponent = 2.0;
  };
  // REQUIRES: delta_ref > 0, both exponents >= 1.
  TravelStops(Side compression, Side extension, double delta_ref)
      : compression_(compression), extension_(extension), delta_ref_(delta_ref) {}
  double Force(double x, double v, const double* state) const override {
    if (x < -compression_.gap) {
      return -StopForce(-x - compression_.gap, compression_.f_ref, delta_ref_,
                        compression_.exponent);
    }
    if (x > extension_.gap) {
      return StopForce(x - extension_.gap, extension_.f_ref, delta_ref_, extension_.exponent);
    }
    return 0.0;
  }
  Linearisation Linearise() const override { return {0.0, 0.0}; }
  std::optional<PiecewiseAffine> Pieces() const override {
    if (compression_.exponent != 1.0 || extension_.exponent != 1.0) return std::nullopt;
    return LinearStopPieces(compression_.gap, compression_.f_ref / delta_ref_, extension_.gap,
                            extension_.f_ref / delta_ref_);
  }

 private:
  Side compression_, extension_;
  double delta_ref_;
};

class FreePlay final : public ForceElement {
 public:
  // REQUIRES: b >= 0.
  FreePlay(double k, double b) : k_(k), b_(b) {}
  double Force(double x, double v, const double* state) const override {
    return -k_ * std::clamp(x, -b_, b_);
  }
  std::optional<PiecewiseAffine> Pieces() const override {
    return ClampPieces(PiecewiseAffine::Axis::kDeflection, -k_, b_);
  }
  // About zero the band removes k (for b > 0).
  Linearisation Linearise() const override { return {b_ > 0.0 ? -k_ : 0.0, 0.0}; }

 private:
  double k_, b_;
};

class VelocityKnee final : public ForceElement {
 public:
  // REQUIRES: v_knee >= 0.
  VelocityKnee(double d, double v_knee) : d_(d), v_knee_(v_knee) {}
  double Force(double x, double v, const double* state) const override {
    return d_ * std::clamp(v, -v_knee_, v_knee_);
  }
  std::optional<PiecewiseAffine> Pieces() const override {
    return ClampPieces(PiecewiseAffine::Axis::kRate, d_, v_knee_);
  }
  Linearisation Linearise() const override { return {0.0, v_knee_ > 0.0 ? d_ : 0.0}; }

 private:
  double d_, v_knee_;
};

class PolytropicSpring final : public ForceElement {
 public:
  // REQUIRES: h > 0, kappa > 0.
  PolytropicSpring(double k, double h, double kappa, bool tangent)
      : k_(k), h_(h), kappa_(kappa), tangent_(tangent) {}
  double Force(double x, double v, const double* state) const override {
    const double ratio = std::max(1.0 + x / h_, 0.05);  // volume over its static value
    const double gas = -(k_ * h_ / kappa_) * (std::pow(ratio, -kappa_) - 1.0);
    return tangent_ ? gas : gas - k_ * x;
  }
  Linearisation Linearise() const override { return {tangent_ ? k_ : 0.0, 0.0}; }

 private:
  double k_, h_, kappa_;
  bool tangent_;
};

// Registers rebound_stop, travel_stops, free_play, velocity_knee and polytropic_spring.
void AddTravelElementTypes(std::vector<ElementType>* types);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_TRAVEL_ELEMENTS_H_
