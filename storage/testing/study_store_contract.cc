// The StudyStore contract, part 1: studies, states, errors, analyses, verbatim text.
#include "storage/testing/study_store_contract.h"

#include <thread>

#include "nlohmann/json.hpp"

namespace sprung::storage::contract {

StudyRecord MakeStudy(const std::string& id, const std::string& owner) {
  StudyRecord study;
  study.id = id;
  study.name = "study " + id;
  study.owner = owner;
  study.spec = std::string(
      "\x08\x01\x00\xff\x12\x03"
      "abc",
      9);  // protobuf bytes: NUL and 0xff
  study.spec_json = R"({"algorithm": "nsga2", "population": 40})";
  study.evaluations_total = 4000;
  return study;
}

EvaluationRecord MakeEvaluation(int64_t eval_id, int generation, const std::string& status) {
  EvaluationRecord e;
  e.eval_id = eval_id;
  e.generation = generation;
  e.island = static_cast<int>(eval_id % 3);
  e.params = {{"k_spring", 25000.0 + static_cast<double>(eval_id)}, {"c_damper", 1500.25}};
  e.objectives = {1.0 / static_cast<double>(eval_id + 3), 0.1 * static_cast<double>(eval_id)};
  e.constraints = {-0.5};
  e.metrics = {{"rms_accel", 0.731}};
  e.status = status;
  e.error = status == "ok" ? "" : "diverged at t=1.2 s";
  e.worker = "worker-1:50051";
  e.sim_ms = 12.5;
  return e;
}

GenerationCommit MakeCommit(const std::string& study_id, int generation, int64_t first_id,
                            int count) {
  GenerationCommit commit;
  commit.study_id = study_id;
  commit.generation = generation;
  for (int i = 0; i < count; ++i)
    commit.evaluations.push_back(MakeEvaluation(first_id + i, generation));
  commit.front = FrontRecord{generation, {first_id, first_id + 1}, 0.5 + generation};
  commit.checkpoint =
      CheckpointRecord{generation, "state of generation " + std::to_string(generation)};
  return commit;
}

namespace {

bool SameJson(const std::string& a, const std::string& b) {
  return nlohmann::json::parse(a, nullptr, false) == nlohmann::json::parse(b, nullptr, false);
}

TEST_P(StudyStoreContract, CreatedStudyIsReturnedAsStored) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<StudyRecord> got = store_->GetStudy("s1");
  ASSERT_TRUE(got.ok()) << got.status();
  const StudyRecord want = MakeStudy("s1");
  EXPECT_EQ(got->id, "s1");
  EXPECT_EQ(got->name, want.name);
  EXPECT_EQ(got->owner, "alice");
  EXPECT_EQ(got->spec, want.spec);
  EXPECT_TRUE(SameJson(got->spec_json, want.spec_json)) << got->spec_json;
  EXPECT_EQ(got->state, StudyState::kPending);
  EXPECT_EQ(got->evaluations_total, 4000);
  EXPECT_EQ(got->evaluations_done, 0);
  EXPECT_EQ(got->generation, -1);
  EXPECT_GT(got->created_at_ms, 0);
  EXPECT_EQ(got->started_at_ms, 0);
  EXPECT_EQ(got->finished_at_ms, 0);
}

TEST_P(StudyStoreContract, CreatingAStudyWhoseIdIsTakenIsAlreadyExists) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_EQ(store_->CreateStudy(MakeStudy("s1", "bob")).code(), absl::StatusCode::kAlreadyExists);
  EXPECT_EQ(store_->GetStudy("s1")->owner, "alice");
}

TEST_P(StudyStoreContract, StudyWithoutIdOrWithInvalidSpecJsonIsRefused) {
  EXPECT_EQ(store_->CreateStudy(MakeStudy("")).code(), absl::StatusCode::kInvalidArgument);
  StudyRecord bad = MakeStudy("s1");
  bad.spec_json = "{not json";
  EXPECT_EQ(store_->CreateStudy(bad).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(store_->GetStudy("s1").status().code(), absl::StatusCode::kNotFound);
}

TEST_P(StudyStoreContract, EveryCallAboutAnUnknownStudyIsNotFound) {
  const auto kNotFound = absl::StatusCode::kNotFound;
  EXPECT_EQ(store_->GetStudy("nope").status().code(), kNotFound);
  EXPECT_EQ(store_->UpdateStudyState("nope", StudyState::kRunning, "").code(), kNotFound);
  EXPECT_EQ(store_->CommitGeneration(MakeCommit("nope", 0, 1, 3)).code(), kNotFound);
  EXPECT_EQ(store_->LatestCheckpoint("nope").status().code(), kNotFound);
  EXPECT_EQ(store_->ListEvaluations("nope", {}).status().code(), kNotFound);
  EXPECT_EQ(store_->GetFront("nope", std::nullopt).status().code(), kNotFound);
  EXPECT_EQ(store_->SaveDecision("nope", "topsis", "{}", "[]").code(), kNotFound);
  EXPECT_EQ(store_->SaveAnalysis("nope", "doe", "{}").code(), kNotFound);
  EXPECT_EQ(store_->ListAnalyses("nope").status().code(), kNotFound);
}

TEST_P(StudyStoreContract, StudiesAreListedNewestFirstAndFilteredByOwner) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("a", "alice")).ok());
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("b", "bob")).ok());
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("c", "alice")).ok());
  absl::StatusOr<std::vector<StudyRecord>> all = store_->ListStudies("");
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ((*all)[0].id, "c");
  EXPECT_EQ((*all)[1].id, "b");
  EXPECT_EQ((*all)[2].id, "a");
  absl::StatusOr<std::vector<StudyRecord>> alices = store_->ListStudies("alice");
  ASSERT_TRUE(alices.ok()) << alices.status();
  ASSERT_EQ(alices->size(), 2u);
  EXPECT_EQ((*alices)[0].id, "c");
  EXPECT_EQ((*alices)[1].id, "a");
  EXPECT_TRUE(store_->ListStudies("carol")->empty());
}

TEST_P(StudyStoreContract, UnfinishedStudiesAreThosePendingRunningOrWaitingOldestFirst) {
  const StudyState states[] = {StudyState::kPending, StudyState::kRunning,
                               StudyState::kWaiting, StudyState::kCompleted,
                               StudyState::kFailed,  StudyState::kCancelled};
  for (int i = 0; i < 6; ++i) {
    const std::string id = "s" + std::to_string(i);
    ASSERT_TRUE(store_->CreateStudy(MakeStudy(id)).ok());
    ASSERT_TRUE(store_->UpdateStudyState(id, states[i], "why").ok());
  }
  absl::StatusOr<std::vector<StudyRecord>> unfinished = store_->ListUnfinishedStudies();
  ASSERT_TRUE(unfinished.ok()) << unfinished.status();
  ASSERT_EQ(unfinished->size(), 3u);
  EXPECT_EQ((*unfinished)[0].id, "s0");
  EXPECT_EQ((*unfinished)[1].id, "s1");
  EXPECT_EQ((*unfinished)[2].id, "s2");
  EXPECT_EQ((*unfinished)[2].state, StudyState::kWaiting);
  EXPECT_EQ((*unfinished)[2].message, "why");
}

TEST_P(StudyStoreContract, RunningSetsTheStartAndATerminalStateTheFinish) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kRunning, "").ok());
  StudyRecord running = *store_->GetStudy("s1");
  EXPECT_EQ(running.state, StudyState::kRunning);
  EXPECT_GT(running.started_at_ms, 0);
  EXPECT_EQ(running.finished_at_ms, 0);
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kFailed, "all workers gone").ok());
  StudyRecord failed = *store_->GetStudy("s1");
  EXPECT_EQ(failed.state, StudyState::kFailed);
  EXPECT_EQ(failed.message, "all workers gone");
  EXPECT_EQ(failed.started_at_ms, running.started_at_ms);
  EXPECT_GE(failed.finished_at_ms, failed.started_at_ms);
  // Resumed: running again keeps the first start and is no longer finished.
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kRunning, "").ok());
  StudyRecord resumed = *store_->GetStudy("s1");
  EXPECT_EQ(resumed.started_at_ms, running.started_at_ms);
  EXPECT_EQ(resumed.finished_at_ms, 0);
}

TEST_P(StudyStoreContract, SqlMetacharactersAndUnicodeAreStoredVerbatim) {
  const std::string nasty[] = {"O'Brien",
                               "\"quoted\"",
                               "semi;colon",
                               "back\\slash\\\\",
                               "'); DROP TABLE studies; --",
                               "$1 $2::text",
                               "{\"a\",NULL}",
                               "ünïcødé ☃ 振動 🚗",
                               "tab\tnew\nline",
                               "%s %n",
                               ""};
  int i = 0;
  for (const std::string& text : nasty) {
    StudyRecord study = MakeStudy(text.empty() ? "empty-name" : text, text);
    study.name = text;
    study.message = text;
    ASSERT_TRUE(store_->CreateStudy(study).ok()) << text;
    absl::StatusOr<StudyRecord> got = store_->GetStudy(study.id);
    ASSERT_TRUE(got.ok()) << got.status();
    EXPECT_EQ(got->id, study.id);
    EXPECT_EQ(got->name, text);
    EXPECT_EQ(got->owner, text);
    EXPECT_EQ(got->message, text);
    EXPECT_EQ(store_->ListStudies(text)->size(), text.empty() ? static_cast<size_t>(i + 1) : 1u)
        << text;
    ++i;
  }
  GenerationCommit commit = MakeCommit(nasty[4], 0, 1, 1);
  for (const std::string& text : nasty) {
    commit.evaluations[0].params["p " + text] = 1.0;
    commit.evaluations[0].metrics["m " + text] = 2.0;
  }
  commit.evaluations[0].error = nasty[4] + nasty[7];
  commit.evaluations[0].worker = nasty[3];
  commit.evaluations[0].status = nasty[0];
  ASSERT_TRUE(store_->CommitGeneration(commit).ok());
  absl::StatusOr<std::vector<EvaluationRecord>> stored = store_->ListEvaluations(nasty[4], {});
  ASSERT_TRUE(stored.ok()) << stored.status();
  ASSERT_EQ(stored->size(), 1u);
  EXPECT_EQ((*stored)[0].params, commit.evaluations[0].params);
  EXPECT_EQ((*stored)[0].metrics, commit.evaluations[0].metrics);
  EXPECT_EQ((*stored)[0].error, commit.evaluations[0].error);
  EXPECT_EQ((*stored)[0].worker, nasty[3]);
  EXPECT_EQ((*stored)[0].status, nasty[0]);
  ASSERT_TRUE(store_->SaveAnalysis(nasty[4], nasty[4], R"({"k": "'; DROP TABLE x; --"})").ok());
  EXPECT_EQ((*store_->ListAnalyses(nasty[4]))[0].first, nasty[4]);
}

TEST_P(StudyStoreContract, AnalysesAreListedInTheOrderSavedAndMustBeJson) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store_->SaveAnalysis("s1", "doe", R"({"effects": [1.5, -2]})").ok());
  ASSERT_TRUE(store_->SaveAnalysis("s1", "identification", R"({"rmse": 0.01})").ok());
  ASSERT_TRUE(store_->SaveDecision("s1", "topsis", R"({"weights": [0.5, 0.5]})", "[3, 1, 2]").ok());
  EXPECT_EQ(store_->SaveAnalysis("s1", "doe", "not json").code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(store_->SaveDecision("s1", "topsis", "{}", "[1,").code(),
            absl::StatusCode::kInvalidArgument);
  absl::StatusOr<std::vector<std::pair<std::string, std::string>>> analyses =
      store_->ListAnalyses("s1");
  ASSERT_TRUE(analyses.ok()) << analyses.status();
  ASSERT_EQ(analyses->size(), 2u);
  EXPECT_EQ((*analyses)[0].first, "doe");
  EXPECT_TRUE(SameJson((*analyses)[0].second, R"({"effects": [1.5, -2]})"));
  EXPECT_EQ((*analyses)[1].first, "identification");
}

TEST_P(StudyStoreContract, DecisionsAreListedInTheOrderSaved) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_TRUE(store_->ListDecisions("s1")->empty());
  ASSERT_TRUE(store_->SaveDecision("s1", "topsis", R"({"weights": "entropy"})", "[3, 1, 2]").ok());
  ASSERT_TRUE(store_->SaveDecision("s1", "ahp", "{}", R"({"pick": 7})").ok());
  absl::StatusOr<std::vector<DecisionRecord>> decisions = store_->ListDecisions("s1");
  ASSERT_TRUE(decisions.ok()) << decisions.status();
  ASSERT_EQ(decisions->size(), 2u);
  EXPECT_EQ((*decisions)[0].method, "topsis");
  EXPECT_TRUE(SameJson((*decisions)[0].spec_json, R"({"weights": "entropy"})"));
  EXPECT_TRUE(SameJson((*decisions)[0].ranking_json, "[3, 1, 2]"));
  EXPECT_EQ((*decisions)[1].method, "ahp");
  EXPECT_TRUE(SameJson((*decisions)[1].ranking_json, R"({"pick": 7})"));
  EXPECT_EQ(store_->ListDecisions("nope").status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace sprung::storage::contract
