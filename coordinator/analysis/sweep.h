// One-at-a-time parameter sweeps around a nominal design (the sports car TOPSIS paper,
// docs/references.md, 004: ks from 10,000 to 200,000 N/m in steps of 10,000 at cs = 1,000 N s/m,
// then cs from 500 to 10,000 in steps of 500 at ks = 100,000). A plan lists every candidate (all
// parameters, the swept one set); once evaluated, a SweepTable of metrics per candidate feeds
// Topsis directly. Pure functions; thread-safe.
//
//   SweepPlanOptions plan;
//   plan.nominal = {{"ks", 29300}, {"cs", 3000}};
//   plan.axes = {{.parameter = "ks", .start = 1e4, .stop = 2e5, .step = 1e4,
//                 .hold = {{"cs", 1000}}}};
//   SPRUNG_ASSIGN_OR_RETURN(std::vector<SweepCandidate> candidates, PlanSweeps(plan));
#ifndef SPRUNG_COORDINATOR_ANALYSIS_SWEEP_H_
#define SPRUNG_COORDINATOR_ANALYSIS_SWEEP_H_

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/analysis/criteria_weights.h"

namespace sprung::analysis {

struct SweepAxis {
  std::string parameter;
  double start = 0;
  double stop = 0;
  // Exactly one of step and count. step: start, start + step, ... up to stop (included when
  // it lies on the grid, within 1e-9 of a step); its sign must lead from start to stop.
  // count: that many points evenly from start to stop inclusive (>= 2, or 1 when
  // start == stop).
  std::optional<double> step;
  std::optional<int> count;
  // Values that replace the nominal ones during this sweep only (the sports car paper sweeps ks at
  // cs = 1,000 although the nominal cs is 3,000).
  std::vector<std::pair<std::string, double>> hold;
};

struct SweepPlanOptions {
  std::vector<std::pair<std::string, double>> nominal;  // the held design
  std::vector<SweepAxis> axes;                          // swept in this order

  // OK, or INVALID_ARGUMENT naming the field (axes[i].step, nominal[j], ...): names
  // non-empty and not repeated, values finite, step non-zero and pointing from start to
  // stop, at most 100,000 points per axis.
  absl::Status Validate() const;
};

struct SweepCandidate {
  std::string id;                            // "<parameter>=<value>", unique within a plan
  int axis = 0;                              // index into SweepPlanOptions::axes
  std::string parameter;                     // the swept parameter
  double value = 0;                          // its value here
  std::map<std::string, double> parameters;  // nominal, then hold, then the swept value
};

// The values of one axis. REQUIRES: the axis passed Validate.
std::vector<double> SweepValues(const SweepAxis& axis);

// Every axis's candidates, axis by axis, values in sweep order.
absl::StatusOr<std::vector<SweepCandidate>> PlanSweeps(const SweepPlanOptions& options);

// Evaluated sweep: one row of metric values per candidate.
struct SweepTable {
  std::vector<std::string> metrics;
  std::vector<SweepCandidate> candidates;
  Matrix values;  // candidates x metrics
};

// The rows of `table` swept along `parameter` (all rows when it is empty) as a TOPSIS
// decision matrix, with the candidate index of each row in `rows`.
// NOT_FOUND when no candidate sweeps `parameter`; INVALID_ARGUMENT when the table is ragged.
absl::StatusOr<Matrix> SweepDecisionMatrix(const SweepTable& table, const std::string& parameter,
                                           std::vector<int>* rows);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_SWEEP_H_
