// Drives one force element with a prescribed harmonic deflection x(t) = A sin(2 pi f t), as a
// component test rig does, integrating the element's internal state with classic RK4 (and its
// AfterStep hook after every step, exactly as the model solver does). The base of the dynamic
// stiffness analysis; also useful on its own to trace a hysteresis loop.
// Pure functions; thread-safe (the element is only read).
#ifndef SPRUNG_WORKER_SIM_ANALYSIS_HARMONIC_DRIVE_H_
#define SPRUNG_WORKER_SIM_ANALYSIS_HARMONIC_DRIVE_H_

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "worker/sim/elements/element.h"

namespace sprung::sim {

struct HarmonicDriveOptions {
  // Cycles run first and discarded, so that the start from rest (an element's virgin curve, a
  // Maxwell transient with time constant c / k) has died out. 8 is ample for a time constant
  // below one period; elements slower than the drive need more.
  int transient_cycles = 8;
  // Cycles analysed after the transient. Averaging more cycles only helps elements whose
  // response is not yet periodic.
  int cycles = 4;
  // Internal steps per cycle, at least; raised to keep h <= 2 pi / (steps_per_rate * rate) for
  // an element with InternalRate() = rate. 2000 makes RK4's error on a smooth response ~1e-12.
  int min_steps_per_cycle = 2000;
  // Steps per period of the element's internal rate (the model solver uses 20).
  int steps_per_rate = 40;
  // Refuse a drive that would need more internal steps than this (a very stiff internal rate
  // at a low frequency).
  double max_steps = 2.0e8;

  // OK, or INVALID_ARGUMENT naming the offending field.
  absl::Status Validate() const;
};

struct DriveSample {
  double t = 0.0;                 // s
  double x = 0.0;                 // m
  double v = 0.0;                 // m/s
  double force = 0.0;             // N, tension positive
  const double* state = nullptr;  // the element's state after the step (valid during the call)
};

// Internal steps per cycle the drive would use (>= options.min_steps_per_cycle).
double StepsPerCycle(const ForceElement& element, double frequency_hz,
                     const HarmonicDriveOptions& options);

// Runs transient_cycles + cycles periods from rest (x = 0, the element's initial state) and
// calls on_step after every internal step (with analysed == true for the last `cycles`
// periods). Samples of an analysed cycle are uniform, start one step after the cycle's start
// and end on its end, so that sums over them are periodic quadratures.
// INVALID_ARGUMENT for bad options, amplitude <= 0, frequency <= 0, or too many steps.
absl::Status DriveSine(const ForceElement& element, double amplitude, double frequency_hz,
                       const HarmonicDriveOptions& options,
                       const std::function<void(const DriveSample& s, bool analysed)>& on_step);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ANALYSIS_HARMONIC_DRIVE_H_
