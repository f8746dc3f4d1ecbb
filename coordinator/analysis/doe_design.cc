#include "coordinator/analysis/doe_design.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/random.h"
#include "common/status_macros.h"

namespace sprung::analysis {
namespace {

absl::Status ValidateFactors(const std::vector<DoeFactor>& factors, bool check_levels) {
  if (factors.empty()) return absl::InvalidArgumentError("factors: none given");
  std::set<std::string> names;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const DoeFactor& f = factors[i];
    const std::string field = absl::StrCat("factors[", i, "]");
    if (f.name.empty()) return FieldError(absl::StrCat(field, ".name"), "empty");
    if (!names.insert(f.name).second) {
      return FieldError(absl::StrCat(field, ".name"), absl::StrCat(f.name, " repeated"));
    }
    if (!std::isfinite(f.low) || !std::isfinite(f.high) || !(f.low < f.high)) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, " (", f.name, "): low and high must be finite with low < high"));
    }
    if (check_levels && f.levels < 2) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ".levels (", f.name, "): must be >= 2"));
    }
  }
  return absl::OkStatus();
}

// Fisher-Yates with the project's PRNG: the same permutation for a seed everywhere.
void Shuffle(std::vector<int>& items, Random& random) {
  for (std::size_t i = items.size(); i > 1; --i) {
    std::swap(items[i - 1], items[random.UniformInt(i)]);
  }
}

double Natural(const DoeFactor& f, double coded) {
  return f.low + (coded + 1.0) / 2.0 * (f.high - f.low);
}

}  // namespace

absl::Status FullFactorialOptions::Validate() const {
  SPRUNG_RETURN_IF_ERROR(ValidateFactors(factors, /*check_levels=*/true));
  if (replicates < 1) return absl::InvalidArgumentError("replicates: must be >= 1");
  if (blocks < 1) return absl::InvalidArgumentError("blocks: must be >= 1");
  if (replicates % blocks != 0) {
    return absl::InvalidArgumentError(absl::StrCat("blocks: ", blocks,
                                                   " does not divide replicates (", replicates,
                                                   "); each block holds whole replicates"));
  }
  return absl::OkStatus();
}

absl::StatusOr<Design> FullFactorial(const FullFactorialOptions& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  double cells = 1;
  for (const DoeFactor& f : options.factors) cells *= f.levels;
  if (cells * options.replicates > 1e6) {
    return absl::InvalidArgumentError("factors: the design would exceed 1,000,000 runs");
  }
  const int per_replicate = static_cast<int>(cells);
  const int per_block = options.replicates / options.blocks;

  Design design;
  design.factors = options.factors;
  for (int replicate = 0; replicate < options.replicates; ++replicate) {
    for (int cell = 0; cell < per_replicate; ++cell) {
      DesignRun run;
      run.standard_order = replicate * per_replicate + cell + 1;
      run.replicate = replicate + 1;
      run.block = replicate / per_block + 1;
      // Mixed-radix digits of `cell`, first factor least significant (Yates order).
      int rest = cell;
      for (const DoeFactor& f : options.factors) {
        const int level = rest % f.levels;
        rest /= f.levels;
        const double coded = -1.0 + 2.0 * level / (f.levels - 1);
        run.coded.push_back(coded);
        // The end levels are exactly low and high, not low + 2 * half-range.
        run.values.push_back(level == 0              ? f.low
                             : level == f.levels - 1 ? f.high
                                                     : Natural(f, coded));
      }
      design.runs.push_back(std::move(run));
    }
  }

  // Run order: block by block; within a block standard order or a shuffle of it.
  Random random(options.seed);
  const int block_size = per_block * per_replicate;
  int next_run = 1;
  for (int block = 0; block < options.blocks; ++block) {
    std::vector<int> members(block_size);
    std::iota(members.begin(), members.end(), block * block_size);
    if (options.randomize) Shuffle(members, random);
    for (int index : members) design.runs[index].run_order = next_run++;
  }
  std::sort(design.runs.begin(), design.runs.end(),
            [](const DesignRun& a, const DesignRun& b) { return a.run_order < b.run_order; });
  return design;
}

absl::Status LatinHypercubeOptions::Validate() const {
  SPRUNG_RETURN_IF_ERROR(ValidateFactors(factors, /*check_levels=*/false));
  if (points < 1) return absl::InvalidArgumentError("points: must be >= 1");
  if (points > 1000000) return absl::InvalidArgumentError("points: at most 1,000,000");
  return absl::OkStatus();
}

absl::StatusOr<Design> LatinHypercube(const LatinHypercubeOptions& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  const int n = options.points;
  Design design;
  design.factors = options.factors;
  design.runs.resize(n);
  for (int i = 0; i < n; ++i) {
    design.runs[i].standard_order = design.runs[i].run_order = i + 1;
  }
  Random random(options.seed);
  for (const DoeFactor& f : options.factors) {
    std::vector<int> bins(n);
    std::iota(bins.begin(), bins.end(), 0);
    Shuffle(bins, random);
    for (int i = 0; i < n; ++i) {
      const double offset = options.centered ? 0.5 : random.UniformReal();
      const double unit = (bins[i] + offset) / n;  // in [bin / n, (bin + 1) / n)
      design.runs[i].coded.push_back(2.0 * unit - 1.0);
      design.runs[i].values.push_back(f.low + unit * (f.high - f.low));
    }
  }
  return design;
}

}  // namespace sprung::analysis
