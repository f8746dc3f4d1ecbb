// The sections of the bench suite (bench/suite_main.cc). Each prints Markdown to stdout and
// records its targets; RunTargetSummary prints them as one table at the end.
#ifndef SPRUNG_BENCH_SECTIONS_H_
#define SPRUNG_BENCH_SECTIONS_H_

#include <string>

#include "bench/bench_util.h"

namespace sprung::bench {

void RunSimulationSection(const SuiteOptions& options);
void RunAccuracySection(const SuiteOptions& options);
// The accuracy section's request for `name`, a case label without its backticks (e.g.
// "quarter_car + 3e9 N/m bump_stop") or a built-in model: `seconds` of class C road at 20 m/s,
// outputs at 1 kHz, the RMS of every output and three PSD bands of the first (the cases whose
// evaluations per second docs/performance.md sets a target for).
v1::EvaluateRequest AccuracyTargetRequest(const std::string& name, double seconds);
void RunServiceSection(const SuiteOptions& options);
void RunCoordinatorSection(const SuiteOptions& options);
void RunReplicaSection(const SuiteOptions& options);
void RunStorageSection(const SuiteOptions& options);
void RunOptimiserSection(const SuiteOptions& options);

// A recorded target: met when measured >= threshold (higher_is_better) or <= threshold.
void RecordTarget(const std::string& what, const std::string& target, double measured,
                  double threshold, bool higher_is_better, int decimals);
void RunTargetSummary();

}  // namespace sprung::bench

#endif  // SPRUNG_BENCH_SECTIONS_H_
