// What the identified model still misses, so that a run says whether its last model explains
// the records down to their noise or what is left and where. After the loop ends, the final
// fit's residual is compared with the records' noise floor (noise_floor.h), and a
// non-parametric force F(x, v) at the site connections (the force_map element: the
// Masri-Caughey restoring-force surface on a 9 x 7 grid over the fit window's deflection and
// rate) is fitted to that residual with everything else held. The map's validation error
// bounds what any added force at the sites could still win, and its shape says where the
// missing force acts ("beyond +11 mm and below -11 mm of deflection"). Structure remains when
// the final error is above Acceptance::structure_ratio times the floor, or when the map cuts
// the held-out error by 10 % or more; if the floor says so and the map wins little, the
// missing structure is not a force at the sites (an input, a sensor, another part).
//
// The map is fitted unless the floor is trustworthy (not an upper bound) and the error is at
// it. Its node values are fitted by Levenberg-Marquardt (at most 5 iterations, each one
// batch of a point per visited node) over the nodes the fit window's motion visits, with a
// light second-difference smoothness penalty. The result types are in identify.h.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_RESIDUAL_STRUCTURE_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_RESIDUAL_STRUCTURE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/identify.h"

namespace sprung::coordinator::identification {

// The force map's profiles in words: the ranges of deflection (mm) and of rate (m/s) where
// the profile reaches more than a quarter of its largest magnitude, the larger variation
// first, e.g. "residual force up to 812 N beyond +11.2 mm and below -10.9 mm of deflection".
std::string DescribeWhere(const ResidualForceMap& map);

// REQUIRES: `final_fit` is the loop's last accepted fit (response with series) and
// `diagnosis` its diagnosis. Errors: the evaluator's (CANCELLED) and an observer's.
absl::StatusOr<RemainingStructure> AssessRemainingStructure(const IdentificationProblem& problem,
                                                            const FitOutcome& final_fit,
                                                            const Diagnosis& diagnosis,
                                                            Evaluator& evaluator,
                                                            const RunControl& control, int step);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_RESIDUAL_STRUCTURE_H_
