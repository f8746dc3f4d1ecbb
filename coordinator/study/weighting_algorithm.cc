#include "coordinator/study/weighting_algorithm.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/factory/factory.h"
#include "coordinator/algorithms/state_codec.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

absl::StatusOr<std::unique_ptr<WeightingAlgorithm>> WeightingAlgorithm::Create(
    const Problem& problem, const MigaOptions& base,
    const std::vector<std::vector<double>>& weights) {
  if (weights.empty()) return absl::InvalidArgumentError("weights: at least one weight vector");
  std::unique_ptr<WeightingAlgorithm> w(new WeightingAlgorithm());
  for (size_t k = 0; k < weights.size(); ++k) {
    AlgorithmOptions options;
    options.name = "miga";
    options.miga = base;
    options.miga.objective_weights = weights[k];
    auto inner = CreateAlgorithm(problem, options);
    if (!inner.ok()) {
      return absl::Status(inner.status().code(),
                          absl::StrCat("weights[", k, "]: ", inner.status().message()));
    }
    w->inner_.push_back(std::move(*inner));
  }
  w->asked_.assign(weights.size(), false);
  return w;
}

bool WeightingAlgorithm::Done() const {
  for (const auto& a : inner_) {
    if (!a->Done()) return false;
  }
  return true;
}

std::vector<CandidatePoint> WeightingAlgorithm::Ask() {
  const int64_t k_count = static_cast<int64_t>(inner_.size());
  std::vector<CandidatePoint> all;
  for (int64_t k = 0; k < k_count; ++k) {
    asked_[k] = !inner_[k]->Done();
    if (!asked_[k]) continue;
    for (CandidatePoint c : inner_[k]->Ask()) {
      c.id = c.id * k_count + k;
      all.push_back(std::move(c));
    }
  }
  return all;
}

absl::Status WeightingAlgorithm::Tell(const std::vector<PointResult>& results) {
  const int64_t k_count = static_cast<int64_t>(inner_.size());
  std::vector<std::vector<PointResult>> split(inner_.size());
  for (PointResult r : results) {
    const int64_t k = r.id % k_count;
    if (r.id < 0 || !asked_[k]) {
      return absl::InvalidArgumentError(absl::StrCat("result id ", r.id, " was not asked"));
    }
    r.id /= k_count;
    split[k].push_back(std::move(r));
  }
  for (int64_t k = 0; k < k_count; ++k) {
    if (!asked_[k]) continue;
    absl::Status s = inner_[k]->Tell(split[k]);
    if (!s.ok()) return absl::Status(s.code(), absl::StrCat("weights[", k, "]: ", s.message()));
    asked_[k] = false;
  }
  ++generation_;
  return absl::OkStatus();
}

std::optional<FrontMember> WeightingAlgorithm::Best(int k) const {
  std::vector<FrontMember> f = inner_[k]->Front();
  if (f.empty()) return std::nullopt;
  FrontMember m = f[0];
  m.id = m.id * static_cast<int64_t>(inner_.size()) + k;
  return m;
}

std::vector<FrontMember> WeightingAlgorithm::Front() const {
  std::vector<FrontMember> front;
  for (int k = 0; k < num_vectors(); ++k) {
    if (auto b = Best(k)) front.push_back(std::move(*b));
  }
  return front;
}

std::string WeightingAlgorithm::Checkpoint() const {
  nlohmann::json inner = nlohmann::json::array();
  for (const auto& a : inner_) inner.push_back(a->Checkpoint());
  return nlohmann::json{{"kind", "weighting"}, {"generation", generation_}, {"inner", inner}}
      .dump();
}

absl::Status WeightingAlgorithm::Restore(const std::string& state) {
  return RestoreGuard([&]() -> absl::Status {
    const nlohmann::json j = nlohmann::json::parse(state);
    if (j.at("kind") != "weighting" || j.at("inner").size() != inner_.size()) {
      return absl::InvalidArgumentError("checkpoint is not of this weighting study");
    }
    for (size_t k = 0; k < inner_.size(); ++k) {
      SPRUNG_RETURN_IF_ERROR(inner_[k]->Restore(j.at("inner")[k].get<std::string>()));
    }
    generation_ = j.at("generation").get<int>();
    asked_.assign(inner_.size(), false);
    return absl::OkStatus();
  });
}

}  // namespace sprung::coordinator
