#include "worker/sim/elements/travel_elements.h"

#include <memory>

namespace sprung::sim {

void AddTravelElementTypes(std::vector<ElementType>* types) {
  types->push_back(
      {{"rebound_stop",
        "Extension (rebound) stop F = f_ref ((x - gap) / delta_ref)^p beyond the gap.",
        {{"gap", "m", "clearance in extension (x > 0)", 0.05, 0.0, 10.0},
         {"f_ref", "N", "force at an overlap of delta_ref", 1000.0, 0.0, 1.0e8},
         {"delta_ref", "m", "reference overlap", 0.01, 1.0e-6, 1.0},
         {"exponent", "-", "progression (1: linear)", 2.0, 1.0, 5.0}}},
       [](std::span<const double> p) {
         return std::make_unique<ReboundStop>(p[0], p[1], p[2], p[3]);
       }});
  types->push_back(
      {{"travel_stops",
        "A compression stop beyond -gap_compression and a rebound stop beyond gap_extension, "
        "each f_ref ((overlap) / delta_ref)^p with its own level and progression.",
        {{"gap_compression", "m", "clearance in compression (x < 0)", 0.05, 0.0, 10.0},
         {"f_compression", "N", "compression stop force at an overlap of delta_ref", 1000.0, 0.0,
          1.0e8},
         {"exponent_compression", "-", "compression stop progression", 2.0, 1.0, 5.0},
         {"gap_extension", "m", "clearance in extension (x > 0)", 0.05, 0.0, 10.0},
         {"f_extension", "N", "rebound stop force at an overlap of delta_ref", 1000.0, 0.0,
          1.0e8},
         {"exponent_extension", "-", "rebound stop progression", 2.0, 1.0, 5.0},
         {"delta_ref", "m", "reference overlap of both sides", 0.01, 1.0e-6, 1.0}}},
       [](std::span<const double> p) {
         return std::make_unique<TravelStops>(TravelStops::Side{p[0], p[1], p[2]},
                                              TravelStops::Side{p[3], p[4], p[5]}, p[6]);
       }});
  types->push_back(
      {{"free_play",
        "Dead band F = -k clamp(x, -b, b): a parallel spring of rate k carries nothing within "
        "+-b.",
        {{"k", "N/m", "stiffness removed within the band", 10000.0, -1.0e8, 1.0e8},
         {"b", "m", "half-width of the band", 0.001, 0.0, 1.0}}},
       [](std::span<const double> p) { return std::make_unique<FreePlay>(p[0], p[1]); }});
  types->push_back(
      {{"velocity_knee",
        "Knee of a damper F = d clamp(v, -v_knee, v_knee): damping d added below v_knee (d > 0 "
        "digressive, d < 0 progressive).",
        {{"d", "N s/m", "damping added below the knee", 1000.0, -1.0e7, 1.0e7},
         {"v_knee", "m/s", "knee velocity", 0.1, 0.0, 100.0}}},
       [](std::span<const double> p) { return std::make_unique<VelocityKnee>(p[0], p[1]); }});
  types->push_back(
      {{"polytropic_spring",
        "Gas spring F = -(k h / kappa) [(1 + x / h)^-kappa - 1] - (1 - tangent) k x: a gas "
        "column of height h compressed polytropically, k its rate at x = 0.",
        {{"k", "N/m", "tangent rate at the static position", 20000.0, -1.0e8, 1.0e8},
         {"h", "m", "gas column height (volume / effective area)", 0.2, 1.0e-4, 100.0},
         {"kappa", "-", "polytropic index (1 isothermal, 1.4 adiabatic air)", 1.4, 0.5, 2.0},
         {"tangent", "-", "1: the whole law; 0: only its excess over the tangent", 1.0, 0.0,
          1.0}}},
       [](std::span<const double> p) {
         return std::make_unique<PolytropicSpring>(p[0], p[1], p[2], p[3] >= 0.5);
       }});
}

}  // namespace sprung::sim
