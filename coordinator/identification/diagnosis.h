// What a fit of the identification loop (identify.h) leaves to look at: the residual of the
// first mapped output over the fit window with its Welch spectra and the site's motion (for the
// result, the report and the resume), and the scales of that motion, which size the candidates
// of the effect library (effects.h). For this folder's engine only; pure functions,
// thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_DIAGNOSIS_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_DIAGNOSIS_H_

#include "coordinator/identification/effects.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/problem.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

// The series of `sim`'s response `r` (taken with series) on the fit and validation windows,
// the residual's and the measurement's spectra (when the fit window holds 16 samples or more),
// and the site deflection with its rate when the response carries one.
Diagnosis Diagnose(const Simulation& sim, const PointResponse& r);

// The motion of the diagnosed fit as the library sizes its effects by: deflection and rate RMS,
// the travel's extremes, the site force's RMS and the command channel's RMS; defaults where
// the problem has no such output.
MotionScales Scales(const IdentificationProblem& problem, const Diagnosis& d,
                    const PointResponse& r);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_DIAGNOSIS_H_
