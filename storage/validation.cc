#include "storage/validation.h"

#include <algorithm>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/text/suggest.h"

namespace sprung::storage {

absl::Status ValidateNewStudy(const StudyRecord& study) {
  if (study.id.empty()) return absl::InvalidArgumentError("study id must not be empty");
  return absl::OkStatus();
}

absl::Status ValidateGenerationCommit(const GenerationCommit& commit) {
  if (commit.study_id.empty()) {
    return absl::InvalidArgumentError("GenerationCommit.study_id must not be empty");
  }
  if (commit.generation < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("GenerationCommit.generation must be >= 0, is ", commit.generation));
  }
  if (commit.front.has_value() && commit.front->generation != commit.generation) {
    return absl::InvalidArgumentError(
        absl::StrCat("GenerationCommit.front.generation (", commit.front->generation,
                     ") differs from GenerationCommit.generation (", commit.generation, ")"));
  }
  if (commit.checkpoint.has_value() && commit.checkpoint->generation != commit.generation) {
    return absl::InvalidArgumentError(
        absl::StrCat("GenerationCommit.checkpoint.generation (", commit.checkpoint->generation,
                     ") differs from GenerationCommit.generation (", commit.generation, ")"));
  }
  std::vector<int64_t> ids;
  ids.reserve(commit.evaluations.size());
  for (const EvaluationRecord& e : commit.evaluations) ids.push_back(e.eval_id);
  std::sort(ids.begin(), ids.end());
  if (auto dup = std::adjacent_find(ids.begin(), ids.end()); dup != ids.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat("GenerationCommit.evaluations has eval_id ", *dup, " more than once"));
  }
  return absl::OkStatus();
}

absl::Status ValidateEvaluationFilter(const EvaluationFilter& filter) {
  if (!filter.status.has_value()) return absl::OkStatus();
  const std::vector<std::string> known = {"ok", "invalid", "failed"};
  if (std::find(known.begin(), known.end(), *filter.status) != known.end()) {
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError(absl::StrCat("status: unknown evaluation status '",
                                                 *filter.status, "' ",
                                                 text::KnownNamesHint(*filter.status, known)));
}

}  // namespace sprung::storage
