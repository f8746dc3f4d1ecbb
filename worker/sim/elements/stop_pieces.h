// The affine pieces (element.h, PiecewiseAffine) of the linear stops and clamps that several
// element types share: a stop of exponent 1 is k times its overlap, a clamp is a band of one
// slope between two constant levels.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_STOP_PIECES_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_STOP_PIECES_H_

#include "worker/sim/elements/element.h"

namespace sprung::sim {

// F = -k_compression (-x - gap_compression) for x < -gap_compression, 0 inside the clearance,
// k_rebound (x - gap_rebound) for x > gap_rebound. A side with k = 0 has no break; zero gaps on
// both sides share one break at 0.
inline PiecewiseAffine LinearStopPieces(double gap_compression, double k_compression,
                                        double gap_rebound, double k_rebound) {
  PiecewiseAffine p;
  if (k_compression != 0.0) {
    p.breaks.push_back(-gap_compression);
    p.pieces.push_back({k_compression, 0.0, k_compression * gap_compression});
  }
  p.pieces.push_back({});
  if (k_rebound != 0.0) {
    if (!p.breaks.empty() && p.breaks.back() == gap_rebound) {
      p.pieces.pop_back();  // no clearance between the sides
    } else {
      p.breaks.push_back(gap_rebound);
    }
    p.pieces.push_back({k_rebound, 0.0, -k_rebound * gap_rebound});
  }
  return p;
}

// F = slope clamp(s, -band, band) for s = x (axis kDeflection) or v (kRate): the slope inside
// the band, the constant levels -+slope band beyond it. band = 0 is no force at all.
inline PiecewiseAffine ClampPieces(PiecewiseAffine::Axis axis, double slope, double band) {
  if (band == 0.0) return {axis, {}, {{}}};
  const bool rate = axis == PiecewiseAffine::Axis::kRate;
  const AffinePiece inside = rate ? AffinePiece{0.0, slope, 0.0} : AffinePiece{slope, 0.0, 0.0};
  return {axis, {-band, band}, {{0.0, 0.0, -slope * band}, inside, {0.0, 0.0, slope * band}}};
}

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_STOP_PIECES_H_
