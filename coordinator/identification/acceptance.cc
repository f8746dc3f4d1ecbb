#include "coordinator/identification/acceptance.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace sprung::coordinator::identification {

std::string Insignificant(const std::vector<Effect>& library, const std::string& effect,
                          const FitSummary& fit, double min_z) {
  for (const Effect& e : library) {
    if (e.name != effect) continue;
    for (const EffectRole& role : e.free) {
      if (!role.strength) continue;
      const std::string name = absl::StrCat(e.name, ".", role.role);
      for (const ParameterEstimate& p : fit.parameters) {
        if (p.name != name) continue;
        const double z = p.std_error > 0 ? std::abs(p.value) / p.std_error : INFINITY;
        if (!(z > min_z)) {
          return absl::StrFormat("%s = %.4g +- %.3g is not significant (|z| = %.2f <= %.1f)",
                                 name, p.value, p.std_error, z, min_z);
        }
      }
    }
  }
  return "";
}

std::string WorseLimit(const FitSummary& current, const FitSummary& refit) {
  for (std::size_t c = 0; c < refit.constraints.size(); ++c) {
    const LimitCheck& now = refit.constraints[c];
    if (now.violation > current.constraints[c].violation * (1.0 + 1e-9)) {
      return absl::StrFormat("violates constraint %s: %.6g %s %.6g", now.name, now.value,
                             now.at_least ? "<" : ">", now.bound);
    }
  }
  return "";
}

std::string Refusal(const Acceptance& acceptance, const std::vector<Effect>& library,
                    const std::string& effect, const FitSummary& current, const FitSummary& refit,
                    double gain, double delta_bic) {
  if (const std::string worse = WorseLimit(current, refit); !worse.empty()) return worse;
  if (gain < acceptance.min_validation_gain) {
    return absl::StrFormat("validation error gain %.2f %% below %.2f %%", 100 * gain,
                           100 * acceptance.min_validation_gain);
  }
  if (const std::string weak = Insignificant(library, effect, refit, acceptance.min_z);
      !weak.empty()) {
    return weak;
  }
  if (delta_bic > -acceptance.min_bic_drop) {
    return absl::StrFormat("BIC change %.1f not below -%.1f", delta_bic, acceptance.min_bic_drop);
  }
  return "";
}

}  // namespace sprung::coordinator::identification
