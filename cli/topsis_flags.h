// The TOPSIS flags shared by `sprung topsis` (offline, on a CSV) and `sprung decide` (on a
// study): --criteria name:cost|benefit[:weight], --weights equal|given|entropy|ahp:FILE and
// the AHP pairwise file (a square CSV whose header and first column name the criteria, in
// any order; entries may be fractions such as 1/3).
#ifndef SPRUNG_CLI_TOPSIS_FLAGS_H_
#define SPRUNG_CLI_TOPSIS_FLAGS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/analysis/topsis.h"

namespace sprung::cli {

// One --criteria value; sets *weighted when it carries a weight. INVALID_ARGUMENT naming the
// flag otherwise.
absl::StatusOr<analysis::TopsisCriterion> ParseCriterion(const std::string& text, bool* weighted);

struct TopsisWeights {
  analysis::TopsisWeighting weighting = analysis::TopsisWeighting::kEqual;
  std::string ahp_path;  // set for ahp:FILE
};

// --weights; empty means given when some criterion has a weight, equal otherwise.
absl::StatusOr<TopsisWeights> ParseWeightsFlag(const std::string& weights, bool weighted);

// The pairwise matrix in `criteria` order. The file's read error as is; INVALID_ARGUMENT
// naming the file and line for bad content.
absl::StatusOr<analysis::Matrix> LoadPairwise(const std::string& path,
                                              const std::vector<analysis::TopsisCriterion>& criteria);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_TOPSIS_FLAGS_H_
