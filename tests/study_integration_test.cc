// Studies end to end: a real PostgreSQL (started by the test), two real sprung-worker
// processes and a real sprung-coordinator, all on loopback, driven over gRPC.
#include <signal.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli/client/proto_file.h"
#include "cli/client/studies_client.h"
#include "coordinator/algorithms/hypervolume.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/testing/local_postgres.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/sprung_cli.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/worker_process.h"

namespace sprung {
namespace {

using cli::StudiesClient;
using testing::CoordinatorProcess;
using ::testing::HasSubstr;
using testing::WorkerProcess;

// Two workers shared by every test of this binary (they are stateless).
class Workers : public ::testing::Environment {
 public:
  static std::vector<std::unique_ptr<WorkerProcess>>& All() {
    static auto* w = new std::vector<std::unique_ptr<WorkerProcess>>();
    return *w;
  }
  void SetUp() override {
    for (int i = 0; i < 2; ++i) {
      auto w = WorkerProcess::Start({});
      ASSERT_TRUE(w.ok()) << w.status();
      All().push_back(std::move(*w));
    }
  }
  void TearDown() override { All().clear(); }
};
const auto* const kWorkers = ::testing::AddGlobalTestEnvironment(new Workers);

std::vector<std::string> WorkerAddresses(int n = 2) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(Workers::All()[i]->address());
  return out;
}

// A fresh database on the shared PostgreSQL server.
std::string FreshDatabase() {
  auto pg = pgtest::LocalPostgres::Shared();
  EXPECT_TRUE(pg.ok()) << pg.status();
  if (!pg.ok()) return "";
  auto db = (*pg)->CreateUniqueDatabase("study");
  EXPECT_TRUE(db.ok()) << db.status();
  return db.ok() ? *db : "";
}

std::unique_ptr<CoordinatorProcess> StartCoordinator(const std::string& db, int workers = 2) {
  testing::CoordinatorProcessOptions options;
  options.db = db;
  options.workers = WorkerAddresses(workers);
  auto c = CoordinatorProcess::Start(options);
  EXPECT_TRUE(c.ok()) << c.status();
  return c.ok() ? std::move(*c) : nullptr;
}

v1::StudySpec LoadExample(const std::string& name) {
  v1::StudySpec spec;
  auto src = testing::SourceDir();
  EXPECT_TRUE(src.ok());
  absl::Status s = cli::ReadMessageFile(*src + "/examples/" + name, &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

v1::StudySpec Zdt1Spec(uint64_t seed, int population, int generations, int n = 30) {
  v1::StudySpec spec = LoadExample("zdt1-nsga2.yaml");
  (*spec.mutable_model()->mutable_parameters())["n"] = n;
  spec.clear_variables();
  for (int i = 1; i <= n; ++i) {
    auto* v = spec.add_variables();
    v->set_name("x" + std::to_string(i));
    v->set_lower(0);
    v->set_upper(1);
  }
  spec.set_seed(seed);
  spec.mutable_algorithm()->mutable_nsga2()->set_population_size(population);
  spec.mutable_algorithm()->mutable_nsga2()->set_generations(generations);
  return spec;
}

bool Dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) better = true;
  }
  return better;
}

// Checks what the database holds for a finished study: one row per evaluation the study
// reports, unique ids, and a non-dominated front for every generation.
void ExpectStoredStudyIsConsistent(const std::string& db, const v1::Study& study) {
  auto store = storage::PostgresStudyStore::Connect(db, {});
  ASSERT_TRUE(store.ok()) << store.status();
  auto evals = (*store)->ListEvaluations(study.id(), {});
  ASSERT_TRUE(evals.ok()) << evals.status();
  EXPECT_EQ(static_cast<int64_t>(evals->size()), study.evaluations_done());
  std::map<int64_t, const storage::EvaluationRecord*> by_id;
  for (const auto& e : *evals) EXPECT_TRUE(by_id.emplace(e.eval_id, &e).second) << e.eval_id;
  for (int g = 0; g <= study.generation(); ++g) {
    auto front = (*store)->GetFront(study.id(), g);
    ASSERT_TRUE(front.ok() && front->has_value()) << "generation " << g;
    const auto& ids = (*front)->eval_ids;
    for (int64_t a : ids) {
      ASSERT_TRUE(by_id.count(a)) << "front of generation " << g << " names unknown id " << a;
      for (int64_t b : ids) {
        EXPECT_FALSE(Dominates(by_id[a]->objectives, by_id[b]->objectives))
            << "generation " << g << ": " << a << " dominates " << b;
      }
    }
  }
}

TEST(StudyIntegration, Nsga2OnZdt1ReachesMeanHypervolumeAbove120_4OverFiveSeeds) {
  const std::string db = FreshDatabase();
  auto coordinator = StartCoordinator(db);
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  std::vector<std::string> ids;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    auto study = client.Create(Zdt1Spec(seed, 100, 100));
    ASSERT_TRUE(study.ok()) << study.status();
    ids.push_back(study->id());
  }
  double sum = 0;
  for (const auto& id : ids) {
    auto events = client.Watch(id, absl::Minutes(10));
    ASSERT_TRUE(events.ok()) << events.status();
    ASSERT_FALSE(events->empty());
    EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
    auto study = client.Get(id);
    ASSERT_TRUE(study.ok());
    EXPECT_EQ(study->evaluations_done(), 10000);
    auto front = client.Front(id);
    ASSERT_TRUE(front.ok()) << front.status();
    std::vector<std::vector<double>> points;
    for (const auto& p : front->points()) points.push_back({p.objectives(0), p.objectives(1)});
    auto hv = coordinator::Hypervolume(points, {11, 11});
    ASSERT_TRUE(hv.ok());
    EXPECT_NEAR(*hv, front->hypervolume(), 1e-9);
    EXPECT_LE(*hv, 120.0 + 2.0 / 3.0 + 1e-9);
    sum += *hv;
    ExpectStoredStudyIsConsistent(db, *study);
  }
  EXPECT_GE(sum / 5, 120.4);
}

TEST(StudyIntegration, MigaOnTheQuarterCarKeepsTheBestDesignWithinTheTravelConstraint) {
  const std::string db = FreshDatabase();
  auto coordinator = StartCoordinator(db);
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  auto study = client.Create(LoadExample("quarter-car-miga.yaml"));
  ASSERT_TRUE(study.ok()) << study.status();
  auto events = client.Watch(study->id(), absl::Minutes(10));
  ASSERT_TRUE(events.ok()) << events.status();
  ASSERT_FALSE(events->empty());
  EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
  EXPECT_TRUE(events->back().has_best_objective());
  auto done = client.Get(study->id());
  ASSERT_TRUE(done.ok());
  EXPECT_EQ(done->evaluations_done(), 1000);
  auto front = client.Front(study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  ASSERT_EQ(front->points_size(), 1);
  const auto& best = front->points(0);
  EXPECT_LE(best.metrics().at("travel"), 0.04);
  EXPECT_NEAR(best.metrics().at("comfort"), events->back().best_objective(), 1e-12);
  // The optimum beats the nominal seed-004 car (ks 29300, cs 3000) on comfort.
  auto evals = client.Evaluations(study->id());
  ASSERT_TRUE(evals.ok());
  for (const auto& e : *evals) {
    if (e.status() == "ok" && e.metrics().at("travel") <= 0.04) {
      EXPECT_GE(e.metrics().at("comfort"), best.metrics().at("comfort"));
    }
  }
  ExpectStoredStudyIsConsistent(db, *done);
}

// The same quarter-car study as above in 60 evaluations: the coordinator sizes the batch to its
// two workers and stores that in the spec; the best design keeps the travel limit, no feasible
// evaluation beats it, and it comes within 1 % of the best comfort MIGA's 1,000 evaluations
// find (the test above).
TEST(StudyIntegration, BayesianInSixtyEvaluationsComesWithinOnePercentOfMigasThousandOnTheQuarterCar) {
  const std::string db = FreshDatabase();
  auto coordinator = StartCoordinator(db);
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  double miga_best = 0.0;
  for (const char* example : {"quarter-car-miga.yaml", "quarter-car-bayesian.yaml"}) {
    auto study = client.Create(LoadExample(example));
    ASSERT_TRUE(study.ok()) << study.status();
    auto events = client.Watch(study->id(), absl::Minutes(10));
    ASSERT_TRUE(events.ok()) << events.status();
    ASSERT_FALSE(events->empty());
    ASSERT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
    auto front = client.Front(study->id());
    ASSERT_TRUE(front.ok()) << front.status();
    ASSERT_EQ(front->points_size(), 1);
    const double best = front->points(0).metrics().at("comfort");
    if (std::string(example) == "quarter-car-miga.yaml") {
      miga_best = best;
      continue;
    }
    auto done = client.Get(study->id());
    ASSERT_TRUE(done.ok());
    EXPECT_EQ(done->spec().algorithm().bayesian().batch_size(), 2);
    EXPECT_EQ(done->evaluations_done(), 60);
    EXPECT_LE(front->points(0).metrics().at("travel"), 0.04);
    auto evals = client.Evaluations(study->id());
    ASSERT_TRUE(evals.ok());
    for (const auto& e : *evals) {
      if (e.status() == "ok" && e.metrics().at("travel") <= 0.04) {
        EXPECT_GE(e.metrics().at("comfort"), best);
      }
    }
    std::printf("comfort: MIGA-1000 %.6f m/s^2, Bayesian-60 %.6f m/s^2 (%+.3f %%)\n", miga_best,
                best, 100.0 * (best / miga_best - 1.0));
    EXPECT_LE(best, 1.01 * miga_best);
    ExpectStoredStudyIsConsistent(db, *done);
  }
}

// Runs `spec` to the end and returns the finished study.
v1::Study RunToCompletion(StudiesClient& client, const v1::StudySpec& spec) {
  auto study = client.Create(spec);
  EXPECT_TRUE(study.ok()) << study.status();
  if (!study.ok()) return {};
  auto events = client.Watch(study->id(), absl::Minutes(10));
  EXPECT_TRUE(events.ok()) << events.status();
  EXPECT_TRUE(events.ok() && !events->empty() && events->back().state() == v1::COMPLETED);
  auto done = client.Get(study->id());
  EXPECT_TRUE(done.ok()) << done.status();
  return done.ok() ? *done : v1::Study{};
}

// Warm start through the service: a study given a finished study's 20 evaluations skips its
// Latin hypercube (its first generation is one batch of 2 points, where the cold study's was
// 2 d + 1 = 5). A warm start from an unknown study, an unfinished one or one without these
// variables is refused naming the entry, and nothing is stored.
TEST(StudyIntegration, ABayesianWarmStartTakesAFinishedStudysEvaluationsAndRefusesBadSources) {
  const std::string db = FreshDatabase();
  auto coordinator = StartCoordinator(db);
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  auto first_generation = [&](const std::string& id) {
    auto evals = client.Evaluations(id);
    EXPECT_TRUE(evals.ok()) << evals.status();
    int n = 0;
    for (const auto& e : *evals) n += e.generation() == 0;
    return n;
  };
  v1::StudySpec cold = LoadExample("quarter-car-bayesian.yaml");
  cold.mutable_algorithm()->mutable_bayesian()->set_evaluations(20);
  const v1::Study earlier = RunToCompletion(client, cold);
  ASSERT_EQ(earlier.evaluations_done(), 20);
  EXPECT_EQ(first_generation(earlier.id()), 5);

  v1::StudySpec warm = cold;
  warm.mutable_algorithm()->mutable_bayesian()->set_evaluations(6);
  warm.mutable_algorithm()->mutable_bayesian()->add_warm_start(earlier.id());
  const v1::Study seeded = RunToCompletion(client, warm);
  EXPECT_EQ(seeded.evaluations_done(), 6);
  EXPECT_EQ(first_generation(seeded.id()), 2);
  auto front = client.Front(seeded.id());
  ASSERT_TRUE(front.ok()) << front.status();
  ASSERT_EQ(front->points_size(), 1);  // its own evaluations only
  EXPECT_LE(front->points(0).metrics().at("travel"), 0.04);

  auto unfinished = client.Create(LoadExample("seed002-cab-miga.yaml"));
  ASSERT_TRUE(unfinished.ok()) << unfinished.status();
  auto listed = client.List();
  ASSERT_TRUE(listed.ok());
  const size_t studies = listed->size();
  const auto refused = [&](v1::StudySpec spec, const std::string& source,
                           const std::string& why) {
    spec.mutable_algorithm()->mutable_bayesian()->clear_warm_start();
    spec.mutable_algorithm()->mutable_bayesian()->add_warm_start(source);
    auto s = client.Create(spec);
    EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument) << source;
    EXPECT_NE(s.status().message().find("algorithm.bayesian.warm_start[0]: "), std::string::npos)
        << s.status();
    EXPECT_NE(s.status().message().find(why), std::string::npos) << s.status();
  };
  refused(warm, "no-such-study", "no study 'no-such-study'");
  refused(warm, unfinished->id(), "a warm start reads finished studies only");
  v1::StudySpec other = LoadExample("zdt1-nsga2.yaml");
  other.mutable_algorithm()->mutable_bayesian();
  refused(other, earlier.id(), "has no variable 'x1'");
  listed = client.List();
  ASSERT_TRUE(listed.ok());
  EXPECT_EQ(listed->size(), studies);
  EXPECT_TRUE(client.Cancel(unfinished->id()).ok());
}

// The final front as (id, objectives) pairs, for exact comparison between runs.
std::vector<std::pair<int64_t, std::vector<double>>> FrontOf(StudiesClient& client,
                                                             const std::string& id) {
  auto front = client.Front(id);
  EXPECT_TRUE(front.ok()) << front.status();
  std::vector<std::pair<int64_t, std::vector<double>>> out;
  if (!front.ok()) return out;
  for (const auto& p : front->points()) {
    out.emplace_back(p.eval_id(),
                     std::vector<double>(p.objectives().begin(), p.objectives().end()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(StudyIntegration, TheSameSpecWithOneWorkerAndWithTwoGivesIdenticalFronts) {
  const v1::StudySpec spec = Zdt1Spec(11, 24, 12, 8);
  std::vector<std::pair<int64_t, std::vector<double>>> fronts[2];
  for (int workers = 1; workers <= 2; ++workers) {
    auto coordinator = StartCoordinator(FreshDatabase(), workers);
    ASSERT_NE(coordinator, nullptr);
    StudiesClient client(coordinator->address());
    v1::StudySpec s = spec;
    s.set_batch_size(workers == 1 ? 7 : 3);  // batching must not matter either
    auto study = client.Create(s);
    ASSERT_TRUE(study.ok()) << study.status();
    auto events = client.Watch(study->id(), absl::Minutes(5));
    ASSERT_TRUE(events.ok());
    EXPECT_EQ(events->back().state(), v1::COMPLETED);
    fronts[workers - 1] = FrontOf(client, study->id());
  }
  EXPECT_FALSE(fronts[0].empty());
  EXPECT_EQ(fronts[0], fronts[1]);
}

TEST(StudyIntegration, ACoordinatorKilledMidStudyResumesAndEndsWithTheSameFront) {
  v1::StudySpec spec = LoadExample("quarter-car-miga.yaml");
  spec.mutable_algorithm()->mutable_miga()->set_generations(16);
  // The uninterrupted reference.
  std::vector<std::pair<int64_t, std::vector<double>>> reference;
  {
    auto coordinator = StartCoordinator(FreshDatabase());
    ASSERT_NE(coordinator, nullptr);
    StudiesClient client(coordinator->address());
    auto study = client.Create(spec);
    ASSERT_TRUE(study.ok()) << study.status();
    ASSERT_TRUE(client.Watch(study->id(), absl::Minutes(10)).ok());
    reference = FrontOf(client, study->id());
  }
  const std::string db = FreshDatabase();
  std::string id;
  {
    auto coordinator = StartCoordinator(db);
    ASSERT_NE(coordinator, nullptr);
    StudiesClient client(coordinator->address());
    auto study = client.Create(spec);
    ASSERT_TRUE(study.ok()) << study.status();
    id = study->id();
    // Kill it once a few generations are stored, in the middle of the study.
    for (int i = 0; i < 2000; ++i) {
      auto s = client.Get(id);
      ASSERT_TRUE(s.ok());
      if (s->generation() >= 4) break;
      absl::SleepFor(absl::Milliseconds(10));
    }
    ASSERT_TRUE(coordinator->process().Signal(SIGKILL).ok());
    ASSERT_TRUE(coordinator->process().Wait(absl::Seconds(10)).ok());
  }
  auto coordinator = StartCoordinator(db);
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  auto events = client.Watch(id, absl::Minutes(10));
  ASSERT_TRUE(events.ok()) << events.status();
  EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
  auto study = client.Get(id);
  ASSERT_TRUE(study.ok());
  EXPECT_EQ(study->evaluations_done(), 1600);
  EXPECT_EQ(FrontOf(client, id), reference);
  ExpectStoredStudyIsConsistent(db, *study);
}

struct BadSpec {
  std::string what;
  std::function<void(v1::StudySpec&)> mutate;
  std::string field;
};

TEST(StudyIntegration, BadSpecsAreRefusedNamingTheFieldAndStoreNothing) {
  auto coordinator = StartCoordinator(FreshDatabase());
  ASSERT_NE(coordinator, nullptr);
  StudiesClient client(coordinator->address());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<BadSpec> cases = {
      {"unknown model", [](auto& s) { s.mutable_model()->set_topology("quarter_cart"); },
       "model.topology"},
      {"unknown variable", [](auto& s) { s.mutable_variables(0)->set_name("kss"); },
       "variables[0].name"},
      {"lower > upper", [](auto& s) { s.mutable_variables(1)->set_lower(20000); },
       "variables[1].lower"},
      {"NaN bound", [nan](auto& s) { s.mutable_variables(0)->set_upper(nan); },
       "variables[0].upper"},
      {"infinite bound",
       [](auto& s) { s.mutable_variables(0)->set_upper(std::numeric_limits<double>::infinity()); },
       "variables[0].upper"},
      {"unknown metric kind",
       [](auto& s) { s.mutable_objectives(0)->mutable_metric()->set_kind("rmss"); },
       "objectives[0].metric"},
      {"unknown output",
       [](auto& s) { s.mutable_constraints(0)->mutable_metric()->set_output("travel"); },
       "constraints[0].metric"},
      {"unknown scenario",
       [](auto& s) { s.mutable_objectives(0)->mutable_metric()->set_scenario("road_d"); },
       "objectives[0].metric"},
      {"negative mass", [](auto& s) { (*s.mutable_model()->mutable_parameters())["ms"] = -395; },
       "ms"},
      {"no objectives", [](auto& s) { s.clear_objectives(); }, "objectives"},
      {"repeated names", [](auto& s) { s.mutable_constraints(0)->set_name("comfort"); },
       "constraints[0].name"},
      {"absurd population",
       [](auto& s) { s.mutable_algorithm()->mutable_miga()->set_subpopulation_size(-3); },
       "algorithm.miga"},
      {"absurd budget", [](auto& s) { s.set_max_evaluations(int64_t{1} << 40); },
       "max_evaluations"},
      {"absurd duration", [](auto& s) { s.mutable_scenarios(0)->set_duration(1e9); }, "duration"},
      {"NaN constraint bound", [nan](auto& s) { s.mutable_constraints(0)->set_bound(nan); },
       "constraints[0].bound"},
  };
  const v1::StudySpec good = LoadExample("quarter-car-miga.yaml");
  for (const auto& c : cases) {
    v1::StudySpec spec = good;
    c.mutate(spec);
    auto study = client.Create(spec);
    ASSERT_FALSE(study.ok()) << c.what << " was accepted";
    EXPECT_EQ(study.status().code(), absl::StatusCode::kInvalidArgument) << c.what;
    EXPECT_THAT(std::string(study.status().message()), HasSubstr(c.field)) << c.what;
  }
  auto list = client.List();
  ASSERT_TRUE(list.ok());
  EXPECT_TRUE(list->empty()) << "a refused spec was stored";
}

// Runs the real `sprung` binary with `args`.
testing::CommandResult Sprung(const std::vector<std::string>& args) {
  absl::StatusOr<testing::CommandResult> result = testing::RunSprung(args);
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? *result : testing::CommandResult{};
}

std::string WriteTempFile(const std::string& name, const std::string& text) {
  auto build = testing::BuildDir();
  const std::string path = (build.ok() ? *build : "/tmp") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(StudyIntegration, APoolTargetBalancedByRoundRobinSpreadsBatchesOverBothWorkers) {
  // The path dns:/// takes under Kubernetes or docker compose, with gRPC's ipv4: resolver
  // standing in for DNS: one channel, two addresses, round_robin.
  testing::CoordinatorProcessOptions options;
  options.db = FreshDatabase();
  options.workers = {"ipv4:" + WorkerAddresses()[0] + "," + WorkerAddresses()[1]};
  auto coordinator = CoordinatorProcess::Start(options);
  ASSERT_TRUE(coordinator.ok()) << coordinator.status();
  StudiesClient client((*coordinator)->address());
  // round_robin picks only among connected addresses, so batches sent before the second
  // connection is up all go to the first. 40 generations of 10 batches last long enough for
  // both to connect on a loaded machine (5 generations once finished first).
  v1::StudySpec spec = Zdt1Spec(5, 40, 40, 4);
  spec.set_batch_size(4);
  auto study = client.Create(spec);
  ASSERT_TRUE(study.ok()) << study.status();
  auto events = client.Watch(study->id(), absl::Minutes(5));
  ASSERT_TRUE(events.ok());
  EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
  auto evals = client.Evaluations(study->id());
  ASSERT_TRUE(evals.ok());
  std::set<std::string> workers;
  for (const auto& e : *evals) workers.insert(e.worker());
  EXPECT_EQ(workers.size(), 2u) << "all batches went to one worker";
}

TEST(StudyIntegration, TheCliSubmitsWatchesAndFetchesAStudyAsJsonAndCsv) {
  auto coordinator = StartCoordinator(FreshDatabase());
  ASSERT_NE(coordinator, nullptr);
  const std::string at = coordinator->address();
  const std::string spec = WriteTempFile("cli-zdt1.json", R"({
    "name": "cli zdt1", "model": {"topology": "zdt1", "parameters": {"n": 3}},
    "variables": [{"name": "x1", "lower": 0, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1},
                  {"name": "x3", "lower": 0, "upper": 1}],
    "objectives": [{"name": "f1", "metric": {"output": "f1", "kind": "value"}},
                   {"name": "f2", "metric": {"output": "f2", "kind": "value"}}],
    "algorithm": {"nsga2": {"population_size": 8, "generations": 4}}, "seed": 3})");
  auto submit = Sprung({"submit", spec, "--watch", "--json", "--coordinator", at});
  ASSERT_EQ(submit.exit.code, 0) << submit.stderr_text;
  std::istringstream lines(submit.stdout_text);
  std::string line;
  std::vector<nlohmann::json> events;
  while (std::getline(lines, line)) events.push_back(nlohmann::json::parse(line));
  ASSERT_GE(events.size(), 2u);
  const std::string id = events[0]["id"];
  EXPECT_EQ(events.back()["state"], "completed");
  EXPECT_EQ(events.back()["evaluations_done"], 32);

  auto front = Sprung({"front", id, "--json", "--coordinator", at});
  ASSERT_EQ(front.exit.code, 0) << front.stderr_text;
  const auto f = nlohmann::json::parse(front.stdout_text);
  EXPECT_EQ(f["generation"], 3);
  EXPECT_GE(f["points"].size(), 1u);
  EXPECT_TRUE(f["points"][0]["objectives"][0].is_number());

  auto csv = Sprung({"evaluations", id, "--csv", "--coordinator", at});
  ASSERT_EQ(csv.exit.code, 0) << csv.stderr_text;
  EXPECT_EQ(std::count(csv.stdout_text.begin(), csv.stdout_text.end(), '\n'), 33);

  auto studies = Sprung({"studies", "--json", "--coordinator", at});
  ASSERT_EQ(studies.exit.code, 0);
  EXPECT_EQ(nlohmann::json::parse(studies.stdout_text)[0]["id"], id);
}

TEST(StudyIntegration, TheCliNamesTheFieldOfABadSpecAndFailsOnAnUnknownStudy) {
  auto coordinator = StartCoordinator(FreshDatabase());
  ASSERT_NE(coordinator, nullptr);
  const std::string at = coordinator->address();
  const std::string bad = WriteTempFile("cli-bad.yaml", "model: {topology: zdt1, parameters: {n: 2}}\n"
                                                        "variables: [{name: x1, lower: 0.5, upper: 0.1}]\n"
                                                        "objectives: [{name: a, metric: {output: f1, kind: value}}]\n");
  auto refused = Sprung({"submit", bad, "--coordinator", at});
  EXPECT_EQ(refused.exit.code, 2);
  EXPECT_THAT(refused.stderr_text, HasSubstr("variables[0].lower"));
  const std::string typo = WriteTempFile("cli-typo.yaml", "modle: {topology: quarter_car}\n");
  auto typo_run = Sprung({"submit", typo, "--coordinator", at});
  EXPECT_EQ(typo_run.exit.code, 2);
  EXPECT_THAT(typo_run.stderr_text, HasSubstr("modle"));
  auto unknown = Sprung({"show", "st-0000000000000000", "--coordinator", at});
  EXPECT_EQ(unknown.exit.code, 1);
  EXPECT_THAT(unknown.stderr_text, HasSubstr("st-0000000000000000"));
}

}  // namespace
}  // namespace sprung
