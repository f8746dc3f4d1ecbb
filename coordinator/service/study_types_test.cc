// The study types of issue 5 from spec to stored analysis, with the in-memory store and the
// in-process evaluator (the multi-process path is tests/study_types_test.cc): plan building
// and its refusals, the runner and the finishing analyses, checked against hand
// computations on exactly known static models (zdt1: f1 = x1, g = 1 + 9 x2 for n = 2,
// f2 = g (1 - sqrt(f1 / g))).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "absl/strings/str_cat.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/study_runner.h"
#include "coordinator/study/weighting_algorithm.h"
#include "google/protobuf/util/json_util.h"
#include "nlohmann/json.hpp"
#include "storage/memory/memory_study_store.h"

namespace sprung::coordinator {
namespace {

using nlohmann::json;

v1::StudySpec Spec(const std::string& text) {
  v1::StudySpec spec;
  auto s = google::protobuf::util::JsonStringToMessage(text, &spec);
  EXPECT_TRUE(s.ok()) << s.message() << "\n" << text;
  return spec;
}

constexpr const char* kZdt1 = R"("model": {"topology": "zdt1", "parameters": {"n": 2}},
  "objectives": [{"name": "f1", "metric": {"output": "f1", "kind": "value"}},
                 {"name": "f2", "metric": {"output": "f2", "kind": "value"}}])";

double Zdt1F2(double x1, double x2) {
  const double g = 1 + 9 * x2;
  return g * (1 - std::sqrt(x1 / g));
}

struct Ran {
  storage::MemoryStudyStore store;
  Progress last;
  std::map<std::string, json> analyses;
  std::vector<storage::DecisionRecord> decisions;
  std::vector<storage::EvaluationRecord> evaluations;
};

std::unique_ptr<Ran> RunSpec(const v1::StudySpec& spec) {
  auto ran = std::make_unique<Ran>();
  auto plan = BuildStudyPlan(spec, "s1");
  EXPECT_TRUE(plan.ok()) << plan.status();
  if (!plan.ok()) return ran;
  storage::StudyRecord record;
  record.id = "s1";
  record.evaluations_total = (*plan)->evaluations_total;
  EXPECT_TRUE(ran->store.CreateStudy(record).ok());
  InProcessEvaluator evaluator(2);
  ProgressHub hub(Progress{});
  StudyRunner runner(**plan, &ran->store, &evaluator, &hub);
  runner.Start();
  runner.Join();
  ran->last = hub.Latest();
  auto analyses = ran->store.ListAnalyses("s1");
  auto decisions = ran->store.ListDecisions("s1");
  auto evaluations = ran->store.ListEvaluations("s1", {});
  EXPECT_TRUE(analyses.ok() && decisions.ok() && evaluations.ok());
  if (!analyses.ok() || !decisions.ok() || !evaluations.ok()) return ran;
  for (const auto& [kind, text] : *analyses) ran->analyses[kind] = json::parse(text);
  ran->decisions = *decisions;
  ran->evaluations = *evaluations;
  return ran;
}

TEST(StudyTypes, DoeTwoByTwoGivesTheHandComputedEffectsOfZdt1) {
  auto ran = RunSpec(Spec(std::string("{") + kZdt1 + R"(,
    "variables": [{"name": "x1", "lower": 0.25, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1}],
    "algorithm": {"doe": {"replicates": 2, "blocks": 2}}, "seed": 3})"));
  ASSERT_EQ(ran->last.state, storage::StudyState::kCompleted) << ran->last.message;
  ASSERT_EQ(ran->evaluations.size(), 8u);
  const json& doe = ran->analyses.at("doe");
  // f1 = x1 exactly: effect 0.75 (low-to-high change), nothing else, no residual.
  const json& f1 = doe["responses"][0];
  std::map<std::string, double> effect;
  for (const auto& c : f1["coefficients"]) {
    if (c["effect"].is_number()) effect[c["term"]] = c["effect"];
  }
  EXPECT_NEAR(effect.at("x1"), 0.75, 1e-12);
  EXPECT_NEAR(effect.at("x2"), 0.0, 1e-12);
  EXPECT_NEAR(effect.at("x1*x2"), 0.0, 1e-12);
  // f2 at the four corners, by hand: effect x1 = mean(high x1) - mean(low x1), etc.
  const double a = Zdt1F2(0.25, 0), b = Zdt1F2(1, 0), c = Zdt1F2(0.25, 1), d = Zdt1F2(1, 1);
  std::map<std::string, double> e2;
  for (const auto& co : doe["responses"][1]["coefficients"]) {
    if (co["effect"].is_number()) e2[co["term"]] = co["effect"];
  }
  EXPECT_NEAR(e2.at("x1"), (b + d - a - c) / 2, 1e-12);
  EXPECT_NEAR(e2.at("x2"), (c + d - a - b) / 2, 1e-12);
  EXPECT_NEAR(e2.at("x1*x2"), (a + d - b - c) / 2, 1e-12);
  // Two blocks of whole replicates of a deterministic model: the block term is zero.
  EXPECT_EQ(doe["runs"].size(), 8u);
  EXPECT_TRUE(doe["excluded"].empty());
}

TEST(StudyTypes, SweepTopsisMatchesAHandComputedClosenessOnTheStoredTable) {
  auto ran = RunSpec(Spec(std::string("{") + kZdt1 + R"(,
    "algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0.1, "stop": 0.9, "count": 5,
                                      "hold": {"x2": 0.5}}],
                            "decision": {"criteria": [{"name": "f1"}, {"name": "f2"}],
                                         "weighting": "ENTROPY"}}}})"));
  ASSERT_EQ(ran->last.state, storage::StudyState::kCompleted) << ran->last.message;
  ASSERT_EQ(ran->evaluations.size(), 5u);
  ASSERT_EQ(ran->decisions.size(), 1u);
  const json ranking = json::parse(ran->decisions[0].ranking_json);
  // The decision by hand: entropy weights, vector normalisation, cost criteria.
  std::vector<std::array<double, 2>> x;
  for (const auto& e : ran->evaluations) {
    EXPECT_DOUBLE_EQ(e.params.at("x2"), 0.5);
    x.push_back({e.metrics.at("f1"), e.metrics.at("f2")});
  }
  const double m = static_cast<double>(x.size());
  double w[2], norm[2] = {0, 0}, sum[2] = {0, 0};
  for (const auto& r : x) for (int j = 0; j < 2; ++j) sum[j] += r[j], norm[j] += r[j] * r[j];
  for (int j = 0; j < 2; ++j) {
    double ent = 0;
    for (const auto& r : x) ent -= r[j] / sum[j] * std::log(r[j] / sum[j]);
    w[j] = 1 - ent / std::log(m);
    norm[j] = std::sqrt(norm[j]);
  }
  const double wsum = w[0] + w[1];
  w[0] /= wsum, w[1] /= wsum;
  double best[2] = {1e300, 1e300}, worst[2] = {-1e300, -1e300};
  for (const auto& r : x) for (int j = 0; j < 2; ++j) {
    best[j] = std::min(best[j], w[j] * r[j] / norm[j]);
    worst[j] = std::max(worst[j], w[j] * r[j] / norm[j]);
  }
  for (size_t i = 0; i < x.size(); ++i) {
    double dp = 0, dm = 0;
    for (int j = 0; j < 2; ++j) {
      const double v = w[j] * x[i][j] / norm[j];
      dp += (v - best[j]) * (v - best[j]);
      dm += (v - worst[j]) * (v - worst[j]);
    }
    const double closeness = std::sqrt(dm) / (std::sqrt(dp) + std::sqrt(dm));
    EXPECT_NEAR(ranking["alternatives"][i]["closeness"].get<double>(), closeness, 1e-12) << i;
  }
  const json& sweep = ran->analyses.at("sweep");
  EXPECT_EQ(sweep["rows"].size(), 5u);
  EXPECT_EQ(sweep["decisions"][0]["eval_id"], ranking["pick"]["eval_id"]);
}

TEST(StudyTypes, WeightingFindsEachVectorsOwnOptimumOfZdt1) {
  auto ran = RunSpec(Spec(std::string("{") + kZdt1 + R"(,
    "variables": [{"name": "x1", "lower": 0, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1}],
    "algorithm": {"weighting": {"weights": [{"values": [1, 0], "name": "f1 only"},
                                            {"values": [0, 1], "name": "f2 only"}],
                                "miga": {"islands": 2, "subpopulation_size": 8, "generations": 8}}},
    "seed": 5})"));
  ASSERT_EQ(ran->last.state, storage::StudyState::kCompleted) << ran->last.message;
  EXPECT_EQ(ran->evaluations.size(), 2u * 2 * 8 * 8);
  const json& rows = ran->analyses.at("weighting")["rows"];
  ASSERT_EQ(rows.size(), 2u);
  // Minimising f1 = x1 drives x1 to 0; minimising f2 drives x1 to 1 (f2 = 0 at x1 = g = 1).
  EXPECT_LT(rows[0]["objectives"]["f1"].get<double>(), 0.05);
  EXPECT_GT(rows[1]["params"]["x1"].get<double>(), 0.75);
  EXPECT_LT(rows[1]["objectives"]["f2"].get<double>(), rows[0]["objectives"]["f2"].get<double>());
  EXPECT_LT(rows[0]["objectives"]["f1"].get<double>(), rows[1]["objectives"]["f1"].get<double>());
  EXPECT_EQ(rows[0]["eval_id"].get<int64_t>() % 2, 0);  // vector k owns ids k mod K
  EXPECT_EQ(rows[1]["eval_id"].get<int64_t>() % 2, 1);
}

TEST(StudyTypes, WeightingCheckpointRestoresToTheSameRun) {
  Problem problem;
  problem.variables = {{"x1", 0, 1, false, {}}, {"x2", 0, 1, false, {}}};
  problem.num_objectives = 2;
  MigaOptions miga;
  miga.num_islands = 2;
  miga.subpopulation_size = 4;
  miga.generations = 6;
  miga.seed = 9;
  const std::vector<std::vector<double>> weights = {{1, 0}, {0.5, 0.5}, {0, 1}};
  auto tell = [](Algorithm& a) {
    std::vector<PointResult> results;
    for (const auto& c : a.Ask()) {
      results.push_back({c.id, true, {c.x[0], Zdt1F2(c.x[0], c.x[1])}, {}});
    }
    ASSERT_TRUE(a.Tell(results).ok());
  };
  auto whole = WeightingAlgorithm::Create(problem, miga, weights);
  auto first = WeightingAlgorithm::Create(problem, miga, weights);
  auto second = WeightingAlgorithm::Create(problem, miga, weights);
  ASSERT_TRUE(whole.ok() && first.ok() && second.ok());
  while (!(*whole)->Done()) tell(**whole);
  for (int g = 0; g < 3; ++g) tell(**first);
  ASSERT_TRUE((*second)->Restore((*first)->Checkpoint()).ok());
  while (!(*second)->Done()) tell(**second);
  const auto a = (*whole)->Front(), b = (*second)->Front();
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k].id, b[k].id);
    EXPECT_EQ(a[k].x, b[k].x);
  }
}

TEST(StudyTypes, ValidationReportsNominalAgainstTheBestOnEveryScenarioWithChecks) {
  // Quarter car (ref. 004) on a 10 mm sine; validated on two other sines.
  auto sine = [](const char* name, double hz) {
    return absl::StrCat(R"({"name": ")", name, R"(", "duration": 3, "sample_rate": 200,
      "excitation": {"type": "sine", "parameters": {"amplitude": 0.01, "frequency": )", hz, "}}}");
  };
  const std::string text = absl::StrCat(R"({"model": {"topology": "quarter_car"},
    "variables": [{"name": "cs", "lower": 500, "upper": 6000}],
    "scenarios": [)", sine("train", 1.5), R"(],
    "objectives": [{"name": "acc", "metric": {"output": "body_acc", "kind": "rms"}}],
    "algorithm": {"miga": {"islands": 2, "subpopulation_size": 4, "generations": 3}},
    "validation": {"scenarios": [)", sine("slow", 1.0), ",", sine("fast", 8.0), R"(],
      "metrics": [{"name": "acc_rms", "output": "body_acc", "kind": "rms"}],
      "checks": [{"name": "travel", "metric": {"output": "susp_travel", "kind": "max_abs"},
                  "op": "LESS_EQUAL", "bound": 0.04}]}})");
  auto ran = RunSpec(Spec(text));
  ASSERT_EQ(ran->last.state, storage::StudyState::kCompleted) << ran->last.message;
  const json& v = ran->analyses.at("validation");
  ASSERT_EQ(v["designs"].size(), 2u);  // nominal and the best
  ASSERT_EQ(v["results"].size(), 2u);
  // The nominal row equals a direct evaluation of the model on that scenario.
  v1::StudySpec direct_spec = Spec(absl::StrCat(R"({"model": {"topology": "quarter_car"},
    "variables": [{"name": "cs", "lower": 500, "upper": 6000}], "scenarios": [)", sine("fast", 8.0),
    R"(], "objectives": [{"name": "acc", "metric": {"output": "body_acc", "kind": "rms"}}]})"));
  auto plan = BuildStudyPlan(direct_spec, "x");
  ASSERT_TRUE(plan.ok());
  InProcessEvaluator evaluator(1);
  EvaluateControl control;
  auto out = evaluator.Evaluate({"x", (*plan)->input}, {{"n", {}}}, control);
  ASSERT_TRUE(out.ok());
  EXPECT_DOUBLE_EQ(v["results"][1]["designs"][0]["metrics"]["acc_rms"].get<double>(),
                   (*out)[0].result.metrics.at("acc"));
  for (const auto& s : v["results"]) {
    for (const auto& d : s["designs"]) {
      const double travel = d["checks"]["travel"]["value"];
      EXPECT_EQ(d["checks"]["travel"]["pass"].get<bool>(), travel <= 0.04);
    }
  }
  // The table has both metrics on both scenarios.
  EXPECT_EQ(v["table"].size(), 4u);
}

struct Refusal {
  std::string spec;   // JSON fields after the zdt1 model and objectives
  std::string field;  // expected at the start of the message
};

TEST(StudyTypes, RefusesBadStudyTypeFieldsNamingThem) {
  const std::string vars =
      R"("variables": [{"name": "x1", "lower": 0, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1}])";
  std::vector<Refusal> cases = {
      {vars + R"(, "algorithm": {"weighting": {"weights": [{"values": [1, 0]}, {"values": [1, 0]}, {"values": [1]}]}})",
       "algorithm.weighting.weights[2].values: has 1 weights for 2 objectives"},
      {vars + R"(, "algorithm": {"weighting": {"weights": [{"values": [1, -1]}]}})",
       "algorithm.weighting.weights[0].values[1]"},
      {vars + R"(, "algorithm": {"weighting": {"weights": [{"values": [0, 0]}]}})",
       "algorithm.weighting.weights[0].values: every weight is zero"},
      {vars + R"(, "algorithm": {"weighting": {}})", "algorithm.weighting: give weights"},
      {vars + R"(, "algorithm": {"weighting": {"grid": [{"values": [1]}]}})", "algorithm.weighting.grid"},
      {vars + R"(, "algorithm": {"weighting": {"weights": [{"values": [1, 1]}], "stiffness_frequencies_hz": [10]}})",
       "algorithm.weighting.stiffness_frequencies_hz: model zdt1 has no top mount"},
      {vars + R"(, "algorithm": {"weighting": {"weights": [{"values": [1, 1]}], "miga": {"islands": 0}}})",
       "algorithm.weighting.miga."},
      {vars + R"(, "algorithm": {"doe": {"levels": 1}})", "algorithm.doe.levels"},
      {vars + R"(, "algorithm": {"doe": {"terms": ["x1*x3"]}})", "algorithm.doe.terms[0]"},
      {vars + R"(, "algorithm": {"doe": {"replicates": 3, "blocks": 2}})", "algorithm.doe"},
      {vars + R"(, "algorithm": {"doe": {"points": 5}})", "algorithm.doe.points"},
      {vars + R"(, "algorithm": {"doe": {"design": "LATIN_HYPERCUBE", "replicates": 2}})",
       "algorithm.doe.replicates"},
      {vars + R"(, "algorithm": {"doe": {"optimize": [{"response": "nope"}]}})",
       "algorithm.doe.optimize[0].response"},
      {vars + R"(, "algorithm": {"doe": {"optimize": [{"response": "f1", "goal": "TARGET"}]}})",
       "algorithm.doe.optimize[0].target"},
      {vars + R"(, "algorithm": {"doe": {}}, "max_evaluations": 3)", "max_evaluations"},
      {R"("variables": [{"name": "x1", "lower": 0, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1}],
          "algorithm": {"doe": {"design": "LATIN_HYPERCUBE", "points": 3}})", "algorithm.doe: 3 runs"},
      {vars + R"(, "algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3}]}})",
       "variables: a sweep study"},
      {R"("algorithm": {"sweep": {}})", "algorithm.sweep.axes"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "ks", "start": 0, "stop": 1, "count": 3}]}})",
       "algorithm.sweep.axes[0].parameter"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3, "hold": {"q": 1}}]}})",
       "algorithm.sweep.axes[0].hold[q]"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 5, "count": 3}]}})",
       "algorithm.sweep.axes[0]: x1 = "},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "step": 0.5, "count": 3}]}})",
       "algorithm.sweep.axes[0]"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3}],
                                  "decision": {"criteria": [{"name": "f9"}]}}})",
       "algorithm.sweep.decision.criteria[0].name"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3}],
                                  "decision": {"criteria": [{"name": "f1"}], "weighting": "AHP", "ahp_pairwise": [1, 2]}}})",
       "algorithm.sweep.decision.ahp_pairwise"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3}],
                                  "decision": {"criteria": [{"name": "f1"}], "sweep_parameter": "x2"}}})",
       "algorithm.sweep.decision.sweep_parameter"},
      {R"("algorithm": {"sweep": {"axes": [{"parameter": "x1", "start": 0, "stop": 1, "count": 3}],
                                  "decision": {"criteria": [{"name": "f1", "weight": -1}]}}})",
       "algorithm.sweep.decision.criteria[0].weight"},
  };
  // Validation scenarios need a dynamic model: the seed-004 quarter car.
  const std::string quarter_car = R"("model": {"topology": "quarter_car"},
    "variables": [{"name": "cs", "lower": 500, "upper": 6000}],
    "scenarios": [{"name": "s", "duration": 1, "sample_rate": 100,
                   "excitation": {"type": "step", "parameters": {"height": 0.05}}}],
    "objectives": [{"name": "acc", "metric": {"output": "body_acc", "kind": "rms"}}])";
  const std::vector<Refusal> validation_cases = {
      {R"("validation": {"designs": "FRONT"})", "validation.scenarios"},
      {R"("validation": {"scenarios": [{"name": "a"}, {"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "metrics": [{"output": "body_acc", "kind": "rms"}]})",
       "validation.scenarios[1].name"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}]})", "validation.metrics"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "metrics": [{"scenario": "a", "output": "body_acc", "kind": "rms"}]})",
       "validation.metrics[0].scenario"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "metrics": [{"output": "nope", "kind": "rms"}]})",
       "validation.metrics[0]"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "checks": [{"name": "c", "metric": {"output": "body_acc", "kind": "rms"}, "bound": "Infinity"}]})",
       "validation.checks[0].bound"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "metrics": [{"output": "body_acc", "kind": "rms"}], "designs": "TOPSIS"})",
       "validation.decision.criteria"},
      {R"("validation": {"scenarios": [{"name": "a", "duration": 1, "sample_rate": 100, "excitation": {"type": "step", "parameters": {"height": 0.05}}}], "metrics": [{"output": "body_acc", "kind": "rms"}], "decision": {"criteria": [{"name": "f1"}]}})",
       "validation.decision: only with designs: TOPSIS"},
  };
  for (const auto& c : validation_cases) cases.push_back({"QC" + c.spec, c.field});
  for (const auto& c : cases) {
    const bool qc = c.spec.rfind("QC", 0) == 0;
    const v1::StudySpec spec = Spec(qc ? "{" + quarter_car + "," + c.spec.substr(2) + "}"
                                       : std::string("{") + kZdt1 + "," + c.spec + "}");
    auto plan = BuildStudyPlan(spec, "s");
    ASSERT_FALSE(plan.ok()) << c.spec;
    EXPECT_EQ(plan.status().code(), absl::StatusCode::kInvalidArgument) << c.spec;
    EXPECT_EQ(std::string(plan.status().message()).rfind(c.field, 0), 0u)
        << plan.status().message() << "\n  expected to start with: " << c.field;
  }
}

}  // namespace
}  // namespace sprung::coordinator
