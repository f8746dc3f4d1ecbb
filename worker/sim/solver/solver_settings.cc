#include "worker/sim/solver/solver_settings.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"

namespace sprung::sim {

absl::StatusOr<SolverOptions> ResolveSolver(const SolverSpec& spec, const SolverOptions& base,
                                            const std::string& field) {
  using Method = SolverOptions::Method;
  SolverOptions out = base;
  if (!spec.method.empty()) {
    bool known = false;
    for (Method m : {Method::kAuto, Method::kRungeKutta4, Method::kExact, Method::kAdaptive,
                     Method::kImplicit, Method::kFixedStep}) {
      if (spec.method == MethodName(m)) {
        out.method = m;
        known = true;
      }
    }
    if (!known) {
      return FieldError(field + ".method",
                        absl::StrCat("unknown method '", spec.method,
                                     "' (known: auto, adaptive, implicit, exact, rk4, fixed)"));
    }
  }
  if (spec.rtol != 0.0) {
    if (!(spec.rtol > 0.0 && spec.rtol <= 0.1)) {
      return FieldError(field + ".rtol",
                        absl::StrCat("must be in (0, 0.1] (got ", spec.rtol, ")"));
    }
    out.rtol = spec.rtol;
  }
  if (spec.atol != 0.0) {
    if (!(spec.atol > 0.0 && std::isfinite(spec.atol))) {
      return FieldError(field + ".atol",
                        absl::StrCat("must be positive and finite (got ", spec.atol, ")"));
    }
    out.atol = spec.atol;
  }
  if (spec.max_step != 0.0) {
    if (!(spec.max_step > 0.0 && std::isfinite(spec.max_step))) {
      return FieldError(field + ".max_step",
                        absl::StrCat("must be positive and finite (got ", spec.max_step, " s)"));
    }
    out.adaptive_max_step = spec.max_step;
    out.max_step = spec.max_step;
  }
  if (spec.min_step != 0.0) {
    if (!(spec.min_step > 0.0 && std::isfinite(spec.min_step))) {
      return FieldError(field + ".min_step",
                        absl::StrCat("must be positive and finite (got ", spec.min_step, " s)"));
    }
    if (spec.min_step > out.max_step) {
      return FieldError(field + ".min_step",
                        absl::StrCat("must not exceed the RK4 step bound max_step ", out.max_step,
                                     " s (got ", spec.min_step, " s)"));
    }
    out.min_step = spec.min_step;
  }
  return out;
}

}  // namespace sprung::sim
