// Identification studies through the coordinator (docs/identification.md, "Through the
// coordinator") on a real cluster: its own PostgreSQL, two sprung-worker processes and the
// sprung-coordinator. The record is synthetic, from a quarter car whose truth carries a
// progressive bump stop the nominal model lacks. The stored result must equal, number for
// number, the same loop run in this process (the loop is deterministic and the workers run
// the same simulation), every evaluation the loop made must be stored exactly once (also
// across a coordinator killed during the nominal fit; killed later, the run continues from
// its last step and does only the rest again), and bad specs are refused naming the field with
// nothing stored.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/io/resume_json.h"
#include "coordinator/identification/io/spec_proto.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/reliability/identification_specs.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/shared_cluster.h"
#include "tests/support/reliability/study_cluster.h"
#include "tests/support/binaries.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

namespace id = coordinator::identification;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::StudyCluster;

const absl::Duration kStudyTimeout = absl::Minutes(5);

v1::StudySpec Study(const v1::IdentificationSpec& identification) {
  v1::StudySpec spec;
  spec.set_name(identification.name());
  *spec.mutable_algorithm()->mutable_identification() = identification;
  return spec;
}

// The same loop in this process: the reference the study must reproduce, with the number of
// evaluations made before each of its resume points and the loop step of every evaluation.
struct ReferenceRun {
  id::IdentificationResult result;
  std::vector<int> before;
  std::vector<int> steps;  // by eval id
};
const ReferenceRun& ReferenceWithPoints() {
  static const auto* reference = [] {
    absl::StatusOr<id::IdentificationProblem> problem =
        id::ProblemFromSpec(testing::BumpStopIdentificationSpec(), "");
    EXPECT_TRUE(problem.ok()) << problem.status();
    coordinator::InProcessEvaluator evaluator(2);
    auto* run = new ReferenceRun;
    int evaluations = 0;
    id::RunControl control;
    control.on_evaluated = [&](const id::EvaluatedBatch& b) {
      evaluations += static_cast<int>(b.points->size());
      run->steps.insert(run->steps.end(), b.points->size(), b.step);
      return absl::OkStatus();
    };
    control.on_resume_point = [&](const id::ResumePoint&) { run->before.push_back(evaluations); };
    absl::StatusOr<id::IdentificationResult> r = id::Identify(*problem, evaluator, control);
    EXPECT_TRUE(r.ok()) << r.status();
    if (r.ok()) run->result = *std::move(r);
    return run;
  }();
  return *reference;
}
const id::IdentificationResult& Reference() { return ReferenceWithPoints().result; }

const auto* const kCluster = ::testing::AddGlobalTestEnvironment(new testing::SharedCluster);

StudyCluster* Cluster() { return testing::SharedCluster::Get(); }

// The study's stored analyses of `kind`, parsed.
std::vector<json> Analyses(const std::string& study_id, const std::string& kind) {
  std::vector<json> out;
  absl::StatusOr<v1::StudyResults> results = Cluster()->client().Results(study_id);
  EXPECT_TRUE(results.ok()) << results.status();
  if (!results.ok()) return out;
  for (const v1::StoredAnalysis& a : results->analyses()) {
    if (a.kind() == kind) out.push_back(json::parse(a.json(), nullptr, false));
  }
  return out;
}

// What the finished study stored, checked against the in-process reference: its result, its
// steps and its front; with `every_evaluation_once`, also exactly the reference's evaluations.
void ExpectStoredLikeTheReference(const std::string& study_id, bool every_evaluation_once = true) {
  const id::IdentificationResult& reference = Reference();
  ASSERT_FALSE(reference.steps.empty());
  ASSERT_EQ(reference.effects, std::vector<std::string>{"bump_stop"});

  const std::vector<json> result = Analyses(study_id, "identification");
  ASSERT_EQ(result.size(), 1u);
  // Stored through PostgreSQL's jsonb and back: equal as JSON values, series included.
  EXPECT_TRUE(result[0] == id::ResultToJson(reference, true))
      << result[0].dump().substr(0, 400) << "\nvs\n"
      << id::ResultToJson(reference, true).dump().substr(0, 400);

  const std::vector<json> steps = Analyses(study_id, "identification_step");
  ASSERT_EQ(steps.size(), reference.steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i]["effect"], reference.steps[i].effect) << "step " << i;
    EXPECT_EQ(steps[i]["validation_error"].get<double>(),
              reference.steps[i].fit.validation_error)
        << "step " << i;
  }

  // Every evaluation the loop made, once, with its errors; the front is the best fit.
  absl::StatusOr<testing::StoredEvaluations> stored =
      testing::ReadStoredEvaluations(Cluster()->db(), study_id);
  ASSERT_TRUE(stored.ok()) << stored.status();
  if (every_evaluation_once) {
    EXPECT_EQ(stored->rows, reference.evaluations);
  }
  EXPECT_EQ(static_cast<int64_t>(stored->ids.size()), stored->rows);
  EXPECT_EQ(stored->workers.size(), 2u);
  absl::StatusOr<std::vector<v1::StoredEvaluation>> evaluations =
      Cluster()->client().Evaluations(study_id);
  ASSERT_TRUE(evaluations.ok()) << evaluations.status();
  double best = INFINITY;
  int64_t best_id = -1;
  const std::vector<int>& loop_steps = ReferenceWithPoints().steps;
  for (const v1::StoredEvaluation& e : *evaluations) {
    // The loop step has a field of its own; an identification has no islands.
    ASSERT_TRUE(e.has_step()) << e.eval_id();
    EXPECT_EQ(e.island(), 0) << e.eval_id();
    if (every_evaluation_once) {
      ASSERT_LT(e.eval_id(), static_cast<int64_t>(loop_steps.size()));
      EXPECT_EQ(e.step(), loop_steps[e.eval_id()]) << e.eval_id();
    }
    if (e.status() != "ok") continue;
    ASSERT_EQ(e.objectives_size(), 1);
    EXPECT_EQ(e.objectives(0), e.metrics().at("fit_error"));
    EXPECT_TRUE(e.metrics().contains("validation_error"));
    EXPECT_TRUE(e.params().contains("ks"));
    if (e.objectives(0) < best) best = e.objectives(0), best_id = e.eval_id();
  }
  // The final fitted point was evaluated and stored, so the best stored fit is at least as good.
  EXPECT_LE(best, reference.steps.back().fit.fit_error);
  absl::StatusOr<v1::ParetoFront> front = Cluster()->client().Front(study_id);
  ASSERT_TRUE(front.ok()) << front.status();
  ASSERT_EQ(front->points_size(), 1);
  EXPECT_EQ(front->points(0).eval_id(), best_id);
  // It resumes from its analyses, so it stores no checkpoint.
  auto store = storage::PostgresStudyStore::Connect(Cluster()->db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  absl::StatusOr<std::optional<storage::CheckpointRecord>> checkpoint =
      (*store)->LatestCheckpoint(study_id);
  ASSERT_TRUE(checkpoint.ok()) << checkpoint.status();
  EXPECT_FALSE(checkpoint->has_value());
}

TEST(IdentificationStudy, StoresEveryEvaluationAndTheResultOfTheInProcessLoopExactly) {
  ASSERT_NE(Cluster(), nullptr);
  absl::StatusOr<v1::Study> study = Cluster()->client().Create(Study(testing::BumpStopIdentificationSpec()));
  ASSERT_TRUE(study.ok()) << study.status();
  EXPECT_GT(study->evaluations_total(), 0);
  testing::WatchRecorder watch(Cluster()->coordinator()->address(), study->id(), kStudyTimeout);
  ASSERT_TRUE(watch.Join().ok());
  absl::StatusOr<v1::Study> done =
      testing::WaitUntilFinished(Cluster()->client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  ASSERT_EQ(done->state(), v1::COMPLETED) << done->message();

  // Watchable like any study: running events name the step and phase, the last is COMPLETED.
  ASSERT_FALSE(watch.events().empty());
  EXPECT_EQ(watch.events().back().state(), v1::COMPLETED);
  bool saw_screening = false, saw_refit = false;
  for (const v1::ProgressEvent& e : watch.events()) {
    saw_screening = saw_screening || e.message().find("step 1: screen bump_stop") == 0;
    saw_refit = saw_refit || e.message().find("step 1: refit bump_stop") == 0;
  }
  EXPECT_TRUE(saw_screening);
  EXPECT_TRUE(saw_refit);
  EXPECT_EQ(done->evaluations_done(), Reference().evaluations);
  ExpectStoredLikeTheReference(study->id());
  std::printf("evaluations %d (estimate %lld), %zu progress events, validation %.4f -> %.4f\n",
              Reference().evaluations, static_cast<long long>(study->evaluations_total()),
              watch.events().size(), Reference().initial_validation_error,
              Reference().final_validation_error);
}

// Kills the coordinator once `when` holds of the study, restarts it and waits for the end.
// Returns the resume points the database held at the kill (empty: none) and the evaluation
// rows then and at the end.
struct Restarted {
  std::vector<json> points;
  int64_t rows_at_kill = 0;
  int64_t rows_at_end = 0;
};
Restarted KillMidRunAndFinish(const std::function<bool(const v1::Study&)>& when) {
  Restarted out;
  absl::StatusOr<v1::Study> study =
      Cluster()->client().Create(Study(testing::BumpStopIdentificationSpec()));
  EXPECT_TRUE(study.ok()) << study.status();
  if (!study.ok()) return out;
  absl::StatusOr<v1::Study> midway =
      testing::WaitForStudy(Cluster()->client(), study->id(), when, kStudyTimeout);
  EXPECT_TRUE(midway.ok()) << midway.status();
  EXPECT_NE(midway->state(), v1::COMPLETED) << "the study ended before it could be hurt";
  EXPECT_TRUE(Cluster()->KillCoordinator().ok());
  auto analyses = testing::ReadStoredAnalyses(Cluster()->db(), study->id());
  EXPECT_TRUE(analyses.ok()) << analyses.status();
  if (analyses.ok()) {
    for (const auto& [kind, text] : *analyses) {
      if (kind == "identification_resume") out.points.push_back(json::parse(text));
    }
  }
  absl::StatusOr<testing::StoredEvaluations> at_kill =
      testing::ReadStoredEvaluations(Cluster()->db(), study->id());
  EXPECT_TRUE(at_kill.ok()) << at_kill.status();
  EXPECT_TRUE(Cluster()->StartCoordinator().ok());
  absl::StatusOr<v1::Study> done =
      testing::WaitUntilFinished(Cluster()->client(), study->id(), kStudyTimeout);
  EXPECT_TRUE(done.ok()) << done.status();
  if (!done.ok() || !at_kill.ok()) return out;
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  ExpectStoredLikeTheReference(study->id(), out.points.empty());
  absl::StatusOr<testing::StoredEvaluations> at_end =
      testing::ReadStoredEvaluations(Cluster()->db(), study->id());
  EXPECT_TRUE(at_end.ok()) << at_end.status();
  out.rows_at_kill = at_kill->rows;
  out.rows_at_end = at_end.ok() ? at_end->rows : 0;
  EXPECT_EQ(done->evaluations_done(), out.rows_at_end);
  return out;
}

// Killed during the nominal fit, before any resume point: the deterministic loop runs again
// from the start and each evaluation is stored once.
TEST(IdentificationStudy, AKilledCoordinatorBeforeTheFirstStepStartsAgainAndStoresEachEvaluationOnce) {
  ASSERT_NE(Cluster(), nullptr);
  ASSERT_GT(ReferenceWithPoints().before.at(0), 20);
  const Restarted r =
      KillMidRunAndFinish([](const v1::Study& s) { return s.evaluations_done() >= 20; });
  ASSERT_TRUE(r.points.empty()) << "killed after the nominal fit, too late for this case";
  EXPECT_EQ(r.rows_at_end, Reference().evaluations);
}

// Killed during a step's screening (issue 16, item 6): the loop continues from the last
// resume point, so after the restart it evaluates only what followed that point, plus one
// evaluation per stored step to simulate its series again; the result is the reference's.
TEST(IdentificationStudy, AKilledCoordinatorResumesFromItsLastStepAndDoesOnlyTheRestAgain) {
  ASSERT_NE(Cluster(), nullptr);
  const ReferenceRun& reference = ReferenceWithPoints();
  const int past_nominal = reference.before.at(0) + 20;
  const Restarted r = KillMidRunAndFinish(
      [&](const v1::Study& s) { return s.evaluations_done() >= past_nominal; });
  ASSERT_FALSE(r.points.empty());
  absl::StatusOr<id::ResumePoint> last = id::ResumeFromJson(r.points.back());
  ASSERT_TRUE(last.ok()) << last.status();
  const int k = static_cast<int>(last->steps.size());  // the point the run went on from
  ASSERT_LT(k, static_cast<int>(reference.before.size()));
  const int64_t redone = r.rows_at_end - r.rows_at_kill;
  EXPECT_EQ(redone, reference.result.evaluations - reference.before[k] + k + 1);
  std::printf("killed at %lld evaluations, resumed from step %d: %lld evaluated after the "
              "restart, %d for the whole run\n",
              static_cast<long long>(r.rows_at_kill), k, static_cast<long long>(redone),
              reference.result.evaluations);
}

TEST(IdentificationStudy, ACancelledStudyStopsWithoutAResult) {
  ASSERT_NE(Cluster(), nullptr);
  absl::StatusOr<v1::Study> study = Cluster()->client().Create(Study(testing::BumpStopIdentificationSpec()));
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForStudy(Cluster()->client(), study->id(),
                                    [](const v1::Study& s) { return s.evaluations_done() > 0; },
                                    kStudyTimeout)
                  .ok());
  ASSERT_TRUE(Cluster()->client().Cancel(study->id()).ok());
  absl::StatusOr<v1::Study> done =
      testing::WaitUntilFinished(Cluster()->client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::CANCELLED);
  EXPECT_LT(done->evaluations_done(), Reference().evaluations);
  EXPECT_TRUE(Analyses(study->id(), "identification").empty());
}

TEST(IdentificationStudy, BadSpecsAreRefusedNamingTheFieldAndNothingIsStored) {
  ASSERT_NE(Cluster(), nullptr);
  absl::StatusOr<std::vector<v1::Study>> before = Cluster()->client().List();
  ASSERT_TRUE(before.ok()) << before.status();
  struct Case {
    std::string field;
    std::function<void(v1::StudySpec*)> spoil;
  };
  const std::vector<Case> cases = {
      {"algorithm.identification.records[0].csv",
       [](v1::StudySpec* s) {
         s->mutable_algorithm()->mutable_identification()->mutable_records(0)->set_csv("a.csv");
       }},
      {"variables", [](v1::StudySpec* s) { s->add_variables()->set_name("ks"); }},
      {"algorithm.identification.parameters[1]",
       [](v1::StudySpec* s) {
         s->mutable_algorithm()->mutable_identification()->mutable_parameters(1)->set_lower(9e9);
       }},
      {"algorithm.identification.budget: implies up to",
       [](v1::StudySpec* s) {
         v1::IdentificationBudget* b = s->mutable_algorithm()->mutable_identification()->mutable_budget();
         b->set_islands(2000000000);
         b->set_island_size(2000000000);
         b->set_generations(2000000000);
       }},
      {"algorithm.identification.outputs[0]",
       [](v1::StudySpec* s) {
         s->mutable_algorithm()->mutable_identification()->mutable_outputs(0)->set_column("nope");
       }},
  };
  for (const Case& c : cases) {
    v1::StudySpec spec = Study(testing::BumpStopIdentificationSpec());
    c.spoil(&spec);
    absl::StatusOr<v1::Study> s = Cluster()->client().Create(spec);
    ASSERT_FALSE(s.ok()) << c.field;
    EXPECT_TRUE(absl::IsInvalidArgument(s.status())) << s.status();
    EXPECT_THAT(std::string(s.status().message()), HasSubstr(c.field));
  }
  absl::StatusOr<std::vector<v1::Study>> after = Cluster()->client().List();
  ASSERT_TRUE(after.ok()) << after.status();
  EXPECT_EQ(after->size(), before->size());
}

// The example's CSV record (an independent numpy RK4 simulation) with a small budget, as a file.
std::string CsvSpecFile() {
  const json spec = {
      {"name", "bump stop from a CSV"},
      {"model", {{"topology", "quarter_car"}}},
      {"records",
       {{{"name", "drive"},
         {"csv", testing::SourceDir().value() + "/examples/data/quarter-car-bump-stop.csv"},
         {"time_column", "t"},
         {"t_max", 6.0}}}},
      {"inputs", {{{"column", "road"}, {"target", "road"}}}},
      {"outputs", {{{"column", "body_acc"}, {"target", "body_acc"}},
                   {{"column", "susp_travel"}, {"target", "susp_travel"}}}},
      {"parameters", {{{"name", "ks"}, {"lower", 10000}, {"upper", 60000}, {"initial", 20000}},
                      {{"name", "cs"}, {"lower", 500}, {"upper", 8000}, {"initial", 2000}}}},
      {"fit", {{"record", "drive"}, {"t_end", 4}}},
      {"validation", {{"record", "drive"}, {"t_start", 4}}},
      {"sites", {{"connections", {"suspension"}}, {"deflection_output", "susp_travel"},
                 {"force_output", "susp_force"}, {"damping_parameter", "cs"},
                 {"effects", {"bump_stop", "quadratic_stiffness", "cubic_stiffness"}}}},
      {"budget", {{"islands", 2}, {"island_size", 6}, {"generations", 2}, {"lm_iterations", 25},
                  {"max_effects", 1}, {"batch_size", 8}}}};
  const std::string path = ::testing::TempDir() + "identify-csv-spec.json";
  std::ofstream(path) << spec.dump(2);
  return path;
}

TEST(IdentificationStudy, TheCliOnTheCoordinatorPrintsWhatItPrintsOfflineAndFetchesItAgain) {
  ASSERT_NE(Cluster(), nullptr);
  const std::string spec = CsvSpecFile();
  const std::string address = Cluster()->coordinator()->address();
  absl::StatusOr<testing::CommandResult> offline =
      testing::RunSprung({"identify", spec, "--json", "--quiet"});
  ASSERT_TRUE(offline.ok()) << offline.status();
  ASSERT_EQ(offline->exit.code, 0) << offline->stderr_text;
  const json result = json::parse(offline->stdout_text, nullptr, false);
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result["effects"], json::array({"bump_stop"}));

  // Submitted (the CSV read by the CLI and sent inline), followed, printed: the same bytes.
  absl::StatusOr<testing::CommandResult> remote =
      testing::RunSprung({"identify", spec, "--json", "--coordinator", address});
  ASSERT_TRUE(remote.ok()) << remote.status();
  ASSERT_EQ(remote->exit.code, 0) << remote->stderr_text;
  EXPECT_EQ(remote->stdout_text, offline->stdout_text);
  EXPECT_THAT(remote->stderr_text, HasSubstr("step 1: screen bump_stop"));  // progress lines
  const std::size_t at = remote->stderr_text.find("study ");
  ASSERT_NE(at, std::string::npos) << remote->stderr_text;
  const std::string id = remote->stderr_text.substr(
      at + 6, remote->stderr_text.find_first_of(" \n", at + 6) - at - 6);

  // Fetched again later, with the HTML report: the same result.
  const std::string report = ::testing::TempDir() + "identify-study-report.html";
  absl::StatusOr<testing::CommandResult> again = testing::RunSprung(
      {"identify", "--study", id, "--coordinator", address, "--json", "--report", report});
  ASSERT_TRUE(again.ok()) << again.status();
  ASSERT_EQ(again->exit.code, 0) << again->stderr_text;
  EXPECT_EQ(again->stdout_text, offline->stdout_text);
  EXPECT_GT(std::filesystem::file_size(report), 10000u);
  std::filesystem::remove(report);

  // Detached: the id on stdout, the study runs on without the CLI.
  absl::StatusOr<testing::CommandResult> detached =
      testing::RunSprung({"identify", spec, "--detach", "--coordinator", address});
  ASSERT_TRUE(detached.ok()) << detached.status();
  ASSERT_EQ(detached->exit.code, 0) << detached->stderr_text;
  std::string detached_id = detached->stdout_text;
  while (!detached_id.empty() && detached_id.back() == '\n') detached_id.pop_back();
  absl::StatusOr<v1::Study> done =
      testing::WaitUntilFinished(Cluster()->client(), detached_id, kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();

  // A bad spec fails before anything is sent.
  absl::StatusOr<std::vector<v1::Study>> before = Cluster()->client().List();
  ASSERT_TRUE(before.ok());
  json bad = json::parse(std::ifstream(spec), nullptr, false);
  bad["outputs"][0]["target"] = "seat_acc";
  const std::string bad_path = ::testing::TempDir() + "identify-bad-spec.json";
  std::ofstream(bad_path) << bad.dump();
  absl::StatusOr<testing::CommandResult> refused =
      testing::RunSprung({"identify", bad_path, "--coordinator", address});
  ASSERT_TRUE(refused.ok()) << refused.status();
  EXPECT_EQ(refused->exit.code, 2);
  EXPECT_THAT(refused->stderr_text, HasSubstr("outputs[0].target"));
  absl::StatusOr<std::vector<v1::Study>> after = Cluster()->client().List();
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(after->size(), before->size());
}

}  // namespace
}  // namespace sprung
