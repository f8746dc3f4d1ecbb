#include "coordinator/study/fixed_design_algorithm.h"

#include <algorithm>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "coordinator/algorithms/pareto.h"
#include "coordinator/algorithms/state_codec.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

FixedDesignAlgorithm::FixedDesignAlgorithm(Problem problem, std::vector<FixedPoint> points,
                                           int per_generation)
    : problem_(std::move(problem)), points_(std::move(points)),
      per_generation_(std::max(1, per_generation)) {}

std::vector<CandidatePoint> FixedDesignAlgorithm::Ask() {
  asked_.clear();
  const int64_t end = std::min<int64_t>(next_ + per_generation_, points_.size());
  for (int64_t i = next_; i < end; ++i) {
    asked_.push_back({i, generation_, points_[i].group, points_[i].x});
  }
  return asked_;
}

absl::Status FixedDesignAlgorithm::Tell(const std::vector<PointResult>& results) {
  std::set<int64_t> expected;
  for (const auto& c : asked_) expected.insert(c.id);
  std::set<int64_t> seen;
  for (const auto& r : results) {
    if (!expected.count(r.id) || !seen.insert(r.id).second) {
      return absl::InvalidArgumentError(absl::StrCat("result id ", r.id, " unknown or repeated"));
    }
    if (r.ok && (static_cast<int>(r.objectives.size()) != problem_.num_objectives ||
                 static_cast<int>(r.violations.size()) != problem_.num_constraints)) {
      return absl::InvalidArgumentError(absl::StrCat("result ", r.id, " has the wrong size"));
    }
  }
  if (seen.size() != expected.size()) return absl::InvalidArgumentError("results missing");
  for (const auto& r : results) {
    if (r.ok) told_[r.id] = r;
  }
  next_ += static_cast<int64_t>(asked_.size());
  asked_.clear();
  ++generation_;
  return absl::OkStatus();
}

std::vector<FrontMember> FixedDesignAlgorithm::Front() const {
  std::vector<const PointResult*> feasible;
  for (const auto& [id, r] : told_) {
    if (std::all_of(r.violations.begin(), r.violations.end(), [](double v) { return v <= 0; })) {
      feasible.push_back(&r);
    }
  }
  std::vector<FrontMember> front;
  for (const PointResult* a : feasible) {
    bool dominated = false;
    for (const PointResult* b : feasible) {
      // An equal point with a lower id keeps its place; this one then stays out.
      if (ParetoDominates(b->objectives, a->objectives) ||
          (b->id < a->id && b->objectives == a->objectives)) {
        dominated = true;
        break;
      }
    }
    if (!dominated) front.push_back({a->id, points_[a->id].x, a->objectives, a->violations});
  }
  return front;
}

std::string FixedDesignAlgorithm::Checkpoint() const {
  nlohmann::json told = nlohmann::json::array();
  for (const auto& [id, r] : told_) {
    told.push_back({{"id", id}, {"objectives", DoublesToJson(r.objectives)},
                    {"violations", DoublesToJson(r.violations)}});
  }
  return nlohmann::json{{"kind", "fixed_design"}, {"points", points_.size()},
                        {"next", next_}, {"generation", generation_}, {"told", told}}
      .dump();
}

absl::Status FixedDesignAlgorithm::Restore(const std::string& state) {
  return RestoreGuard([&]() -> absl::Status {
    const nlohmann::json j = nlohmann::json::parse(state);
    if (j.at("kind") != "fixed_design" || j.at("points").get<size_t>() != points_.size()) {
      return absl::InvalidArgumentError("checkpoint is not of this design");
    }
    next_ = j.at("next").get<int64_t>();
    generation_ = j.at("generation").get<int>();
    told_.clear();
    for (const auto& t : j.at("told")) {
      PointResult r;
      r.id = t.at("id").get<int64_t>();
      r.objectives = DoublesFromJson(t.at("objectives"));
      r.violations = DoublesFromJson(t.at("violations"));
      told_[r.id] = r;
    }
    asked_.clear();
    return absl::OkStatus();
  });
}

}  // namespace sprung::coordinator
