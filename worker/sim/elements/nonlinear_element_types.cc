#include "worker/sim/elements/nonlinear_element_types.h"

#include <memory>

#include "worker/sim/elements/berg_friction.h"
#include "worker/sim/elements/bouc_wen.h"
#include "worker/sim/elements/bump_stop.h"
#include "worker/sim/elements/damper_law.h"
#include "worker/sim/elements/maxwell.h"
#include "worker/sim/elements/series_damper_mount.h"
#include "worker/sim/elements/smooth_coulomb.h"

namespace sprung::sim {
namespace {

// Power-law roles shared by maxwell and series_damper_mount (the damping law of the multi-island GA
// cab suspension paper, docs/references.md, 002). The ranges keep the law strictly increasing:
// cp >= 0, |eta| < 1, n > 0.
const ParameterInfo kCp{"cp", "N (s/m)^n", "power-law damping coefficient (0: linear damper)",
                        0.0,  0.0,         1.0e7};
const ParameterInfo kEta{"eta", "-",   "power-law asymmetry, > 0 stiffer in extension (rebound)",
                         0.0,   -0.95, 0.95};
const ParameterInfo kN{"n", "-", "power-law exponent", 1.0, 0.1, 3.0};

}  // namespace

void AddNonlinearElementTypes(std::vector<ElementType>* types) {
  types->push_back(
      {{"smooth_coulomb",
        "Smoothed Coulomb friction F = force tanh(v / v_eps).",
        {{"force", "N", "Coulomb (sliding) friction force", 50.0, 0.0, 1.0e6},
         // The lower bound keeps the band's damping force / v_eps finite.
         {"v_eps", "m/s", "velocity of the smoothing band", 1.0e-3, 1.0e-9, 10.0}}},
       [](std::span<const double> p) { return std::make_unique<SmoothCoulomb>(p[0], p[1]); }});
  types->push_back(
      {{"berg_friction",
        "Berg smooth friction (ref. 000): rate-independent, reference reset at each reversal; "
        "|F| < ffr_max, F = ffr_max / 2 at x = x_fr from rest.",
        {{"ffr_max", "N", "maximum (sliding) friction force", 50.0, 0.0, 1.0e6},
         {"x_fr", "m", "displacement over which friction develops", 2.0e-4, 1.0e-7, 0.1}}},
       [](std::span<const double> p) { return std::make_unique<BergFriction>(p[0], p[1]); }});
  types->push_back(
      {{"maxwell",
        "Maxwell element: spring kd in series with a damper fd [c v + cp (1 + eta sgn v) |v|^n "
        "sgn v]; internal state the damper displacement.",
        {{"kd", "N/m", "series spring stiffness", 2.0e5, 0.0, 1.0e10},
         {"c", "N s/m", "linear damping (> 0: keeps the damper invertible)", 200.0, 1.0e-3, 1.0e7},
         kCp,
         kEta,
         kN,
         {"fd", "-", "scale of the damping curve (ref. 000's Fd)", 1.0, 0.01, 100.0}}},
       [](std::span<const double> p) {
         return std::make_unique<Maxwell>(p[0], DamperLaw{p[1], p[2], p[3], p[4], p[5]});
       }});
  types->push_back(
      {{"bouc_wen",
        "Bouc-Wen hysteresis F = alpha k x + (1 - alpha) k z, "
        "z' = a v - beta |v| |z|^(n-1) z - gamma v |z|^n.",
        {{"k", "N/m", "initial (elastic) stiffness", 1.0e5, 0.0, 1.0e9},
         {"alpha", "-", "post-yield to initial stiffness ratio", 0.1, 0.0, 1.0},
         {"a", "-", "hysteresis amplitude A", 1.0, 0.0, 100.0},
         {"beta", "1/m^n", "hysteresis shape beta (loop dissipative for beta >= |gamma|)", 500.0,
          0.0, 1.0e12},
         {"gamma", "1/m^n", "hysteresis shape gamma", 500.0, -1.0e12, 1.0e12},
         {"n", "-", "smoothness of the yield transition", 1.0, 1.0, 10.0}}},
       [](std::span<const double> p) {
         return std::make_unique<BoucWen>(p[0], p[1], p[2], p[3], p[4], p[5]);
       }});
  types->push_back({{"bump_stop",
                     "Bump and rebound stop: zero inside -gap_compression <= x <= gap_rebound, "
                     "k (overlap)^exponent beyond (a gap beyond any travel disables that side).",
                     {{"gap_compression", "m", "clearance in compression (x < 0)", 0.05, 0.0, 10.0},
                      {"gap_rebound", "m", "clearance in rebound (x > 0)", 0.08, 0.0, 10.0},
                      {"k", "N/m^exponent", "stop stiffness", 1.0e5, 0.0, 1.0e12},
                      {"exponent", "-", "progression (1: linear)", 1.0, 1.0, 5.0}}},
                    [](std::span<const double> p) {
                      return std::make_unique<BumpStop>(p[0], p[1], p[2], p[3]);
                    }});
  types->push_back(
      {{"series_damper_mount",
        "Damper in series with a rubber top mount (ref. 000): damper c v + cp (1 + eta sgn v) "
        "|v|^n sgn v between the second point and a massless node, mount (cubic elastic + Berg "
        "friction + Maxwell) between the node and the first point; the node is an internal "
        "state and the mount deflection (TMD) its first state.",
        {{"c", "N s/m", "damper linear damping (> 0: keeps it invertible)", 1500.0, 1.0, 1.0e6},
         kCp,
         kEta,
         kN,
         {"ke1", "N/m", "mount linear stiffness", 5.0e5, 0.0, 1.0e10},
         {"ke2", "N/m^2", "mount quadratic stiffness", 0.0, -1.0e13, 1.0e13},
         {"ke3", "N/m^3", "mount cubic stiffness", 2.0e10, -1.0e16, 1.0e16},
         {"ffr_max", "N", "mount maximum friction force", 30.0, 0.0, 1.0e5},
         {"x_fr", "m", "mount friction development displacement", 2.0e-4, 1.0e-7, 0.1},
         {"kd", "N/m", "mount Maxwell spring stiffness", 2.0e5, 0.0, 1.0e10},
         {"cd", "N s/m", "mount Maxwell damping (times fd)", 200.0, 1.0e-3, 1.0e7},
         {"fd", "-", "scale of the mount's viscous damping (ref. 000's Fd)", 1.0, 0.01, 100.0}}},
       [](std::span<const double> p) {
         TopMount mount;
         mount.ke1 = p[4];
         mount.ke2 = p[5];
         mount.ke3 = p[6];
         mount.friction = BergLaw{p[7], p[8]};
         mount.kd = p[9];
         mount.cd = p[10];
         mount.fd = p[11];
         return std::make_unique<SeriesDamperMount>(DamperLaw{p[0], p[1], p[2], p[3], 1.0}, mount);
       },
       {{"mount_deflection", "m",
         "top mount deformation (first point - node), extension positive"}}});
}

}  // namespace sprung::sim
