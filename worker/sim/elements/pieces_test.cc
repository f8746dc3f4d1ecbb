// ForceElement::Pieces against Force for every registered element type: where a type says it is
// piecewise affine (at its defaults, and with every exponent set to 1), each piece's
// k x + c v + f must be its Force on both sides of every break, the breaks must be ordered and
// the force continuous across them.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "gtest/gtest.h"
#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {
namespace {

// The parameter sets tried per type: defaults, and defaults with every exponent at 1.
std::vector<std::vector<double>> ValueSets(const ElementType& type) {
  std::vector<double> defaults, linear;
  for (const ParameterInfo& p : type.info.parameters) {
    defaults.push_back(p.default_value);
    linear.push_back(absl::StrContains(p.name, "exponent") ? 1.0 : p.default_value);
  }
  return {defaults, linear};
}

// Points around and between the breaks (and far out), as values of the switching variable.
std::vector<double> Probes(const PiecewiseAffine& p) {
  std::vector<double> s = {-3.0, -0.7, 0.0, 0.4, 2.5};
  for (double b : p.breaks) {
    for (double d : {-1e-3, -1e-6, 1e-6, 1e-3}) s.push_back(b + d);
  }
  return s;
}

int PieceOf(const PiecewiseAffine& p, double s) {
  int i = 0;
  while (i < static_cast<int>(p.breaks.size()) && s > p.breaks[i]) ++i;
  return i;
}

TEST(ElementPieces, ReproduceTheForceOfEveryPiecewiseAffineTypeOnBothSidesOfEachBreak) {
  int piecewise_types = 0;
  for (const ElementType& type : ElementTypes()) {
    bool breaks = false;
    for (const std::vector<double>& values : ValueSets(type)) {
      const std::unique_ptr<ForceElement> e = type.make(values);
      const std::optional<PiecewiseAffine> p = e->Pieces();
      if (!p) continue;
      breaks = breaks || !p->breaks.empty();
      SCOPED_TRACE(type.info.name);
      EXPECT_EQ(e->StateSize(), 0);
      ASSERT_EQ(p->pieces.size(), p->breaks.size() + 1);
      for (size_t i = 1; i < p->breaks.size(); ++i) EXPECT_LT(p->breaks[i - 1], p->breaks[i]);
      const bool rate = p->axis == PiecewiseAffine::Axis::kRate;
      // Continuous across every break, whatever the other variable.
      for (size_t i = 0; i < p->breaks.size(); ++i) {
        for (double other : {-0.3, 0.0, 0.2}) {
          const double x = rate ? other : p->breaks[i], v = rate ? p->breaks[i] : other;
          const AffinePiece &below = p->pieces[i], &above = p->pieces[i + 1];
          EXPECT_NEAR(below.stiffness * x + below.damping * v + below.offset,
                      above.stiffness * x + above.damping * v + above.offset,
                      1e-9 * (std::abs(e->Force(x, v, nullptr)) + 1.0))
              << "break " << p->breaks[i];
        }
      }
      for (double s : Probes(*p)) {
        for (double other : {-0.3, 0.0, 0.2}) {
          const double x = rate ? other : s, v = rate ? s : other;
          const AffinePiece& piece = p->pieces[PieceOf(*p, s)];
          const double affine = piece.stiffness * x + piece.damping * v + piece.offset;
          const double force = e->Force(x, v, nullptr);
          EXPECT_NEAR(affine, force, 1e-9 * (std::abs(force) + 1.0)) << "x " << x << " v " << v;
        }
      }
    }
    if (breaks) ++piecewise_types;
  }
  // The stops of exponent 1 (bump_stop, rebound_stop, travel_stops, reference_stop), the dead
  // band (free_play) and the damper knee (velocity_knee).
  EXPECT_GE(piecewise_types, 6);
}

}  // namespace
}  // namespace sprung::sim
