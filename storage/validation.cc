#include "storage/validation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::storage {

namespace {

// A prediction has one finite mean and one finite sd >= 0 per value; its size is the
// study's objective count, which a store does not know, so only the two must agree.
absl::Status ValidatePrediction(const EvaluationRecord& e, size_t index) {
  if (!e.prediction.has_value()) return absl::OkStatus();
  const PredictionRecord& p = *e.prediction;
  const std::string where = absl::StrCat("GenerationCommit.evaluations[", index, "].prediction");
  if (p.mean.empty() || p.mean.size() != p.sd.size()) {
    return absl::InvalidArgumentError(absl::StrCat(where, ": needs one sd per mean, has ",
                                                   p.mean.size(), " means and ", p.sd.size(),
                                                   " sds"));
  }
  for (size_t j = 0; j < p.mean.size(); ++j) {
    if (!std::isfinite(p.mean[j]) || !std::isfinite(p.sd[j]) || p.sd[j] < 0.0) {
      return absl::InvalidArgumentError(absl::StrCat(where, "[", j, "]: mean ", p.mean[j],
                                                     " and sd ", p.sd[j],
                                                     " must be finite, the sd >= 0"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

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
  for (size_t i = 0; i < commit.evaluations.size(); ++i) {
    SPRUNG_RETURN_IF_ERROR(ValidatePrediction(commit.evaluations[i], i));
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

absl::Status ValidateLeaseRequest(const std::string& holder, std::chrono::milliseconds ttl) {
  if (holder.empty()) return absl::InvalidArgumentError("lease holder must not be empty");
  if (ttl.count() <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("lease ttl must be > 0 ms, is ", ttl.count(), " ms"));
  }
  return absl::OkStatus();
}

absl::Status LeaseHeldError(const Lease& current) {
  return absl::FailedPreconditionError(absl::StrCat(
      "study ", current.study_id, " is leased to ", current.holder, " (epoch ", current.epoch,
      ") until ",
      absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", absl::FromUnixMillis(current.expires_at_ms),
                       absl::UTCTimeZone())));
}

bool SameLease(const Lease& mine, const std::optional<Lease>& stored) {
  return stored.has_value() && stored->study_id == mine.study_id &&
         stored->holder == mine.holder && stored->epoch == mine.epoch;
}

bool StudyEnded(StudyState state) {
  return state == StudyState::kCompleted || state == StudyState::kFailed ||
         state == StudyState::kCancelled;
}

bool IsLeaseLost(const absl::Status& status) {
  return status.code() == absl::StatusCode::kFailedPrecondition &&
         absl::StartsWith(status.message(), "lease lost: ");
}

absl::Status LeaseLostError(const Lease& mine, const std::optional<Lease>& stored) {
  const std::string now =
      stored.has_value()
          ? absl::StrCat("is now leased to ", stored->holder, " (epoch ", stored->epoch, ")")
          : "has no lease";
  return absl::FailedPreconditionError(absl::StrCat("lease lost: study ", mine.study_id, " ",
                                                    now, "; this holder ", mine.holder,
                                                    " had epoch ", mine.epoch));
}

}  // namespace sprung::storage
