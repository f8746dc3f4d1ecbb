// StudyBundle: everything the dashboard and a report draw for one study, as JSON.
//
//   {"study": StudyToJson + {"spec": {"objectives": [{"name", "sense"}], "variables": [...],
//              "algorithm"}},
//    "progress": ProgressToJson (live when the study runs in this coordinator, else from the
//              stored record),
//    "front": FrontToJson, "convergence": ConvergenceAccumulator's, "topsis": TopsisOfFront,
//    "surrogate": SurrogateAccumulator's (surrogate_view.h), or null when not computed,
//    "evaluations": {"total", "shown", "rows": [EvaluationToJson]} (the newest rows),
//    "analyses": [{"kind", "result"}], "decisions": [{"method", "spec", "ranking"}]}
//
// Pure functions of their inputs; thread-safe.
#ifndef SPRUNG_COORDINATOR_HTTP_VIEW_STUDY_BUNDLE_H_
#define SPRUNG_COORDINATOR_HTTP_VIEW_STUDY_BUNDLE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nlohmann/json.hpp"
#include "sprung/v1/studies.pb.h"

namespace sprung::view {

// Per generation, in order: {"generation", "evaluations" (ok ones up to and including it),
// "best": [per objective, best so far in its own sense, or null], "hypervolume" (of that
// generation's stored front, or null)}. Failed and invalid evaluations do not count.
// Evaluations are added one at a time, so a caller following a running study adds only the
// rows stored since its last look. Not thread-safe.
class ConvergenceAccumulator {
 public:
  explicit ConvergenceAccumulator(const v1::StudySpec& spec);
  void Add(const v1::StoredEvaluation& evaluation);
  nlohmann::json ToJson(const std::map<int, double>& hypervolume_by_generation) const;

 private:
  struct Generation {
    int64_t ok = 0;
    std::vector<std::optional<double>> best;  // within this generation
  };
  std::vector<bool> maximise_;
  std::map<int, Generation> generations_;
};

// Generations whose front hypervolume the convergence plot reads: every one up to `max_reads`,
// else multiples of a power-of-two step (so the set read earlier stays a superset of what is
// needed as the study grows), plus `last`. Ascending.
std::vector<int> HypervolumeSampleGenerations(int last, int max_reads);

struct StudyData {
  v1::Study study;
  std::optional<v1::ProgressEvent> progress;  // the live event; derived from `study` if unset
  v1::ParetoFront front;
  std::vector<v1::StoredEvaluation> newest_evaluations;  // in eval_id order
  int64_t evaluations_total = 0;
  nlohmann::json convergence = nlohmann::json::array();  // ConvergenceAccumulator::ToJson
  nlohmann::json surrogate;                               // SurrogateAccumulator::ToJson
  std::vector<std::pair<std::string, std::string>> analyses;  // (kind, result JSON text)
  struct Decision {
    std::string method;        // "topsis", ...
    std::string spec_json;     // what was asked
    std::string ranking_json;  // the answer
  };
  std::vector<Decision> decisions;
};

// The spec summary the charts need: objective names and senses, variable bounds, algorithm.
nlohmann::json SpecSummaryToJson(const v1::StudySpec& spec);

// A progress event from the stored record (what a study not running here last reached).
v1::ProgressEvent ProgressFromStudy(const v1::Study& study);

// TOPSIS (equal weights; minimised objectives are costs, maximised ones benefits) of the
// front's points, named "#<eval_id>", as analysis::TopsisToJson; {"error": why} when it
// cannot rank them (fewer than two points, a constant zero column).
nlohmann::json TopsisOfFront(const v1::StudySpec& spec, const v1::ParetoFront& front);

// Stored analyses as [{"kind", "result"}]; a result that is not valid JSON is kept as text.
nlohmann::json AnalysesToJson(const std::vector<std::pair<std::string, std::string>>& analyses);

// Stored decisions as [{"method", "spec", "ranking"}], JSON parsed as for analyses.
nlohmann::json DecisionsToJson(const std::vector<StudyData::Decision>& decisions);

nlohmann::json StudyBundle(const StudyData& data);

}  // namespace sprung::view

#endif  // SPRUNG_COORDINATOR_HTTP_VIEW_STUDY_BUNDLE_H_
