#include "coordinator/identification/effects.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace sprung::coordinator::identification {

std::vector<std::string> EffectNames() {
  return {"cubic_stiffness",   "quadratic_stiffness", "air_spring",       "bump_stop",
          "rebound_stop",      "travel_stops",        "free_play",        "coulomb_friction",
          "berg_friction",     "asymmetric_damping",  "power_law_damping", "digressive_damping",
          "series_compliance", "maxwell",             "bouc_wen",         "input_friction",
          "input_damping",     "input_bouc_wen",      "time_delay",       "input_lag"};
}

std::vector<Effect> BuildLibrary(const EffectSites& sites, const MotionScales& s,
                                 const std::string& damping_parameter) {
  const double x = std::max(s.deflection_rms, 1e-9);
  const double xmax = std::max(s.deflection_max, x);
  // Each stop's gap spans the travel on its own side: a gap beyond it would never be touched
  // and give the fit no gradient.
  const double xc = std::max(s.compression_max, 0.1 * x), xe = std::max(s.extension_max, 0.1 * x);
  const double v = std::max(s.velocity_rms, 1e-9);
  const double f = std::max(s.force_rms, 1e-9);
  const double u = std::max(s.command_rms, 1e-9);
  const double v_eps = s.friction_velocity > 0.0 ? s.friction_velocity : 0.02 * v;
  std::vector<Effect> all;
  const auto add = [&](Effect e) { all.push_back(std::move(e)); };
  // Bounds span two decades either side of the scale; starts are a tenth of the force scale,
  // small enough not to wreck the fit, large enough for a finite-difference gradient.
  add({"cubic_stiffness", "hardening/softening spring k3 x^3", "polynomial_spring", false, false,
       false, {{"k1", 0.0}, {"k2", 0.0}}, {{"k3", -10 * f / (x * x * x), 10 * f / (x * x * x), 0.0, true}}});
  add({"quadratic_stiffness", "asymmetric spring k2 x^2", "polynomial_spring", false, false, false,
       {{"k1", 0.0}, {"k3", 0.0}}, {{"k2", -10 * f / (x * x), 10 * f / (x * x), 0.0, true}}});
  // A gas spring's excess over its tangent (the fitted ks keeps the rate at the static
  // position); kappa 1.4, air compressed adiabatically at ride frequencies.
  add({"air_spring", "gas spring progression: a column of height h compressed polytropically",
       "polytropic_spring", false, false, false, {{"kappa", 1.4}, {"tangent", 0.0}},
       {{"k", 0.0, 10 * f / x, 0.3 * f / x, true}, {"h", 1.2 * xmax, 100 * xmax, 5 * xmax}}});
  // Stops are fitted as the force at a reference overlap of 0.4 x_max (reference_stop), not
  // as bump_stop's k in N/m^p, which trades off against the exponent.
  add({"bump_stop", "progressive compression stop f_ref ((-x - gap) / delta_ref)^p beyond the gap",
       "reference_stop", false, false, false, {{"delta_ref", 0.4 * xc}},
       {{"gap", 0.0, xc, 0.6 * xc}, {"f_ref", 0.0, 100 * f, 0.5 * f, true},
        {"exponent", 1.0, 4.0, 2.0}}});
  add({"rebound_stop", "progressive extension stop f_ref ((x - gap) / delta_ref)^p beyond the gap",
       "rebound_stop", false, false, false, {{"delta_ref", 0.4 * xe}},
       {{"gap", 0.0, xe, 0.6 * xe}, {"f_ref", 0.0, 100 * f, 0.5 * f, true},
        {"exponent", 1.0, 4.0, 2.0}}});
  add({"travel_stops", "stops at both ends of travel, each with its own gap, level and progression",
       "travel_stops", false, false, false, {{"delta_ref", 0.4 * xmax}},
       {{"gap_compression", 0.0, xc, 0.6 * xc}, {"f_compression", 0.0, 100 * f, 0.5 * f, true},
        {"exponent_compression", 1.0, 4.0, 2.0}, {"gap_extension", 0.0, xe, 0.6 * xe},
        {"f_extension", 0.0, 100 * f, 0.5 * f, true}, {"exponent_extension", 1.0, 4.0, 2.0}}});
  add({"free_play", "free play: the spring carries nothing within +-b (k removed in the band)",
       "free_play", false, false, false, {},
       {{"k", 0.0, 10 * f / x, 0.1 * f / x, true}, {"b", 1e-3 * x, xmax, 0.3 * x}}});
  add({"coulomb_friction", "dry friction F tanh(v / v_eps)", "smooth_coulomb", false, false, false,
       {{"v_eps", v_eps}}, {{"force", 0.0, 2 * f, 0.1 * f, true}}});
  add({"berg_friction", "rate-independent Berg friction (ref. 000)", "berg_friction", false, false,
       false, {}, {{"ffr_max", 0.0, 2 * f, 0.1 * f, true}, {"x_fr", 1e-3 * x, x, 0.05 * x}}});
  add({"asymmetric_damping", "rebound/compression asymmetry d |v|", "asymmetric_damper", false,
       false, false, {{"v_eps", v_eps}}, {{"d", -10 * f / v, 10 * f / v, 0.0, true}}});
  add({"power_law_damping", "power-law damping cp |v|^n sgn v", "power_damper", false, false, false,
       {{"v_eps", v_eps}}, {{"cp", -10 * f / v, 10 * f / v, 0.05 * f / v, true}, {"n", 0.2, 3.0, 0.5}}});
  add({"digressive_damping", "a damper knee: damping d added below v_knee (blow-off valves)",
       "velocity_knee", false, false, false, {},
       {{"d", -10 * f / v, 10 * f / v, 0.1 * f / v, true}, {"v_knee", 0.05 * v, 5 * v, v}}});
  if (!damping_parameter.empty()) {
    add({"series_compliance", "the damper in series with a compliant mount kd", "maxwell", false,
         false, true, {{"cp", 0.0}, {"eta", 0.0}, {"n", 1.0}, {"fd", 1.0}},
         {{"kd", 0.1 * f / x, 1e4 * f / x, 30 * f / x}}});
  }
  add({"maxwell", "viscoelastic branch: spring kd in series with damper c", "maxwell", false,
       false, false, {{"cp", 0.0}, {"eta", 0.0}, {"n", 1.0}, {"fd", 1.0}},
       {{"kd", 1e-2 * f / x, 1e3 * f / x, 0.3 * f / x, true}, {"c", 1e-2 * f / v, 10 * f / v, 0.3 * f / v}}});
  // The exponent n is free: it sets how sharp the yield is (n = 1 the classic smooth loop).
  add({"bouc_wen", "Bouc-Wen hysteresis k z, z' = v - beta |v| |z|^(n-1) z - gamma v |z|^n",
       "bouc_wen", false, false, false, {{"alpha", 0.0}, {"a", 1.0}},
       {{"k", 0.0, 1e3 * f / x, 2 * f / x, true}, {"beta", 0.0, 100 / x, 5 / x},
        {"gamma", -100 / x, 100 / x, 5 / x}, {"n", 1.0, 4.0, 1.0}}});
  add({"input_friction", "yield force growing with the command: u F tanh(v / v_eps)",
       "smooth_coulomb", true, false, false, {{"v_eps", v_eps}}, {{"force", 0.0, 4 * f / u, 0.1 * f / u, true}}});
  add({"input_damping", "viscous damping growing with the command: u c v", "linear_damper", true,
       false, false, {}, {{"c", 0.0, 20 * f / (u * v), 0.1 * f / (u * v), true}}});
  add({"input_bouc_wen", "hysteretic force growing with the command: u k z (Bouc-Wen)",
       "bouc_wen", true, false, false, {{"alpha", 0.0}, {"a", 1.0}},
       {{"k", 0.0, 1e3 * f / (u * x), 2 * f / (u * x), true}, {"beta", 0.0, 100 / x, 5 / x},
        {"gamma", -100 / x, 100 / x, 5 / x}, {"n", 1.0, 4.0, 1.0}}});
  add({"time_delay", "a delay of the measured response (actuator or field lag)",
       kOutputDelayTarget, false, true, false, {},
       {{"delay", -20 * s.sample_interval, 20 * s.sample_interval, 0.0, true}}});
  add({"input_lag", "a first-order lag of the measured input the sites name (field build-up)",
       kInputLagTarget, false, true, false, {},
       {{"tau", 0.0, 50 * s.sample_interval, 2 * s.sample_interval, true}}});

  std::vector<Effect> out;
  for (Effect& e : all) {
    if (!sites.effects.empty() &&
        std::find(sites.effects.begin(), sites.effects.end(), e.name) == sites.effects.end()) {
      continue;
    }
    if (e.scaled && sites.scaled_connection.empty()) continue;
    if (e.element_type == kInputLagTarget && sites.lag_input.empty()) continue;
    if (!e.scaled && !e.delay && sites.connections.empty()) continue;
    out.push_back(std::move(e));
  }
  return out;
}

void ApplyEffect(const Effect& effect, const EffectSites& sites,
                 const std::string& damping_parameter, sim::ModelSpec* model,
                 std::vector<FitParameter>* parameters, std::vector<double>* values) {
  if (effect.delay) {
    const EffectRole& r = effect.free[0];
    parameters->push_back({absl::StrCat(effect.name, ".", r.role), {effect.element_type},
                           r.lower, r.upper, r.initial});
    values->push_back(r.initial);
    return;
  }
  const std::vector<std::string> connections =
      effect.scaled ? std::vector<std::string>{sites.scaled_connection} : sites.connections;
  std::vector<std::vector<std::string>> targets(effect.free.size());
  std::vector<std::string> damper_targets;
  for (const std::string& connection : connections) {
    sim::ConnectionSpec* cs = nullptr;
    for (sim::ConnectionSpec& c : model->connections) {
      if (c.name == connection) cs = &c;
    }
    if (cs == nullptr) {
      model->connections.push_back({connection, false, {}});
      cs = &model->connections.back();
    }
    sim::ElementSpec element{effect.element_type, absl::StrCat(effect.name, "_", connection),
                             effect.fixed};
    for (std::size_t i = 0; i < effect.free.size(); ++i) {
      element.parameters[effect.free[i].role] = effect.free[i].initial;
      targets[i].push_back(absl::StrCat(element.name, ".", effect.free[i].role));
    }
    if (effect.takes_over_damping) damper_targets.push_back(absl::StrCat(element.name, ".c"));
    cs->elements.push_back(std::move(element));
  }
  if (effect.takes_over_damping) {
    for (std::size_t i = 0; i < parameters->size(); ++i) {
      FitParameter& p = (*parameters)[i];
      if (p.name != damping_parameter) continue;
      for (const std::string& t : p.targets.empty() ? std::vector<std::string>{p.name} : p.targets) {
        model->parameters[t] = 0.0;  // the old damper goes; its value moves to the series branch
      }
      p.targets = damper_targets;
      p.lower = std::max(p.lower, 1e-3);  // the Maxwell damper must stay invertible
      (*values)[i] = std::max((*values)[i], p.lower);
    }
  }
  for (std::size_t i = 0; i < effect.free.size(); ++i) {
    const EffectRole& r = effect.free[i];
    parameters->push_back(
        {absl::StrCat(effect.name, ".", r.role), targets[i], r.lower, r.upper, r.initial});
    values->push_back(r.initial);
  }
}

}  // namespace sprung::coordinator::identification
