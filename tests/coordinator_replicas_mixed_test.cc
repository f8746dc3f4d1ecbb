// Three coordinator replicas on one PostgreSQL (issue 19; docs/operations.md, "Several
// coordinators"), as real processes with two real workers: new studies are spread over the
// least loaded replicas, and twelve studies of six kinds survive the SIGKILL of one replica
// and then of the replica that took its studies over. Each completes with every evaluation
// stored once and the evaluations, front and analyses of a single-coordinator run of the same
// spec (the same binary computes both, so they are equal, not close).
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "cli/client/proto_file.h"
#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/binaries.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/reliability/replicas.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(4);

absl::StatusOr<v1::StudySpec> Example(const std::string& file) {
  absl::StatusOr<std::string> src = testing::SourceDir();
  if (!src.ok()) return src.status();
  v1::StudySpec spec;
  absl::Status read = cli::ReadMessageFile(*src + "/examples/" + file, &spec);
  if (!read.ok()) return read;
  return spec;
}

void Shorten(v1::StudySpec& spec, double seconds) {
  for (auto& s : *spec.mutable_scenarios()) s.set_duration(std::min(s.duration(), seconds));
}

// Twelve studies of six kinds, each a few seconds long on two workers.
absl::StatusOr<std::vector<v1::StudySpec>> MixedStudies() {
  std::vector<v1::StudySpec> out;
  for (int seed : {1, 2, 3}) {
    absl::StatusOr<v1::StudySpec> miga = testing::QuarterCarStudy(10);
    if (!miga.ok()) return miga.status();
    miga->set_seed(seed);
    out.push_back(*miga);
    v1::StudySpec zdt = testing::ZdtStudy(absl::StrCat("zdt-", seed), 40, 40);
    zdt.set_seed(seed);
    out.push_back(zdt);
  }
  for (int replicates : {2, 4}) {
    absl::StatusOr<v1::StudySpec> doe = Example("seed003-doe.yaml");
    if (!doe.ok()) return doe.status();
    doe->mutable_algorithm()->mutable_doe()->set_replicates(replicates);
    Shorten(*doe, 1.0);
    out.push_back(*doe);
  }
  for (double seconds : {1.0, 1.5}) {
    absl::StatusOr<v1::StudySpec> sweep = Example("seed004-sweep-topsis.yaml");
    if (!sweep.ok()) return sweep.status();
    Shorten(*sweep, seconds);
    out.push_back(*sweep);
  }
  absl::StatusOr<v1::StudySpec> weighting = Example("seed000-weighting.yaml");
  if (!weighting.ok()) return weighting.status();
  weighting->mutable_algorithm()->mutable_weighting()->mutable_miga()->set_generations(3);
  Shorten(*weighting, 1.0);
  out.push_back(*weighting);
  absl::StatusOr<v1::StudySpec> bayesian = Example("quarter-car-bayesian.yaml");
  if (!bayesian.ok()) return bayesian.status();
  bayesian->mutable_algorithm()->mutable_bayesian()->set_evaluations(24);
  Shorten(*bayesian, 2.0);
  out.push_back(*bayesian);
  return out;
}

// What a study left in the database: each evaluation's objectives, the final front and the
// analyses, for exact comparison.
struct Outcome {
  std::map<int64_t, std::vector<double>> objectives;
  testing::Front front;
  std::vector<std::pair<std::string, std::string>> analyses;
};

absl::StatusOr<Outcome> Read(storage::StudyStore& store, cli::StudiesClient& client,
                             const std::string& id) {
  Outcome out;
  absl::StatusOr<std::vector<storage::EvaluationRecord>> rows = store.ListEvaluations(id, {});
  if (!rows.ok()) return rows.status();
  for (const storage::EvaluationRecord& r : *rows) out.objectives[r.eval_id] = r.objectives;
  if (static_cast<size_t>(rows->size()) != out.objectives.size()) {
    return absl::InternalError(absl::StrCat(id, ": ", rows->size() - out.objectives.size(),
                                            " evaluations stored twice"));
  }
  absl::StatusOr<testing::Front> front = testing::FinalFront(client, id);
  if (front.ok()) out.front = *front;  // a DOE or sweep has none
  absl::StatusOr<std::vector<std::pair<std::string, std::string>>> analyses =
      store.ListAnalyses(id);
  if (!analyses.ok()) return analyses.status();
  out.analyses = *analyses;
  return out;
}

absl::Status WaitAllFinished(cli::StudiesClient& client, const std::vector<std::string>& ids) {
  for (const std::string& id : ids) {
    absl::StatusOr<v1::Study> done = testing::WaitUntilFinished(client, id, kStudyTimeout);
    if (!done.ok()) return done.status();
    if (done->state() != v1::COMPLETED) {
      return absl::InternalError(absl::StrCat(id, " (", done->name(), ") ended ",
                                              v1::StudyState_Name(done->state()), ": ",
                                              done->message()));
    }
  }
  return absl::OkStatus();
}

// Submitted in a burst through one replica, six long studies are placed two on each of
// three: placement counts the studies each replica runs and those still waiting for one.
TEST(CoordinatorReplicas, ABurstOfNewStudiesIsSpreadEvenlyOverTheLeastLoadedReplicas) {
  auto cluster = StudyCluster::Start({.workers = 2, .coordinator_args = testing::ReplicaArgs("replica-a")});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto b = testing::StartReplica(c, "replica-b");
  ASSERT_TRUE(b.ok()) << b.status();
  auto third = testing::StartReplica(c, "replica-c");
  ASSERT_TRUE(third.ok()) << third.status();
  auto store = storage::PostgresStudyStore::Connect(c.db(), {});
  ASSERT_TRUE(store.ok()) << store.status();

  auto spec = testing::QuarterCarStudy(200);  // minutes long: none ends during the test
  ASSERT_TRUE(spec.ok()) << spec.status();
  std::vector<std::string> ids;
  for (int i = 0; i < 6; ++i) {
    auto study = c.client().Create(*spec);
    ASSERT_TRUE(study.ok()) << study.status();
    ids.push_back(study->id());
  }
  std::map<std::string, std::set<std::string>> held;
  const absl::Time until = absl::Now() + absl::Seconds(20);
  size_t leased = 0;
  while (absl::Now() < until) {
    held = testing::LiveLeases(**store);
    leased = 0;
    for (const auto& [holder, studies] : held) leased += studies.size();
    if (leased == ids.size()) break;
    absl::SleepFor(absl::Milliseconds(100));
  }
  ASSERT_EQ(leased, ids.size()) << "not every study was taken up in 20 s";
  for (const char* replica : {"replica-a", "replica-b", "replica-c"}) {
    EXPECT_EQ(held[replica].size(), 2u) << replica;
  }
  for (const std::string& id : ids) ASSERT_TRUE(c.client().Cancel(id).ok());
}

TEST(CoordinatorReplicas, TwelveMixedStudiesSurviveTheKillOfAHolderAndOfItsSuccessor) {
  auto cluster = StudyCluster::Start({.workers = 2, .coordinator_args = testing::ReplicaArgs("replica-a")});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto store = storage::PostgresStudyStore::Connect(c.db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  absl::StatusOr<std::vector<v1::StudySpec>> specs = MixedStudies();
  ASSERT_TRUE(specs.ok()) << specs.status();

  // The reference: the same specs on replica a alone, before the others start.
  std::vector<std::string> reference_ids;
  for (const v1::StudySpec& spec : *specs) {
    auto study = c.client().Create(spec);
    ASSERT_TRUE(study.ok()) << spec.name() << ": " << study.status();
    reference_ids.push_back(study->id());
  }
  ASSERT_TRUE(WaitAllFinished(c.client(), reference_ids).ok());
  std::vector<Outcome> reference;
  for (const std::string& id : reference_ids) {
    absl::StatusOr<Outcome> o = Read(**store, c.client(), id);
    ASSERT_TRUE(o.ok()) << o.status();
    reference.push_back(std::move(*o));
  }

  std::map<std::string, std::unique_ptr<testing::CoordinatorProcess>> others;
  for (const char* name : {"replica-b", "replica-c"}) {
    auto r = testing::StartReplica(c, name);
    ASSERT_TRUE(r.ok()) << r.status();
    others[name] = std::move(*r);
  }
  std::vector<std::string> ids;
  for (const v1::StudySpec& spec : *specs) {
    auto study = c.client().Create(spec);
    ASSERT_TRUE(study.ok()) << spec.name() << ": " << study.status();
    ids.push_back(study->id());
  }

  // Kills `victim` while it holds an unfinished study; returns the studies it held.
  auto kill = [&](const std::string& victim) -> std::set<std::string> {
    std::set<std::string> held;
    const absl::Time until = absl::Now() + absl::Seconds(30);
    while (held.empty() && absl::Now() < until) {
      held = testing::LiveLeases(**store)[victim];
      if (held.empty()) absl::SleepFor(absl::Milliseconds(20));
    }
    EXPECT_FALSE(held.empty()) << victim << " ran nothing to kill it in";
    if (victim == "replica-a") {
      EXPECT_TRUE(c.KillCoordinator().ok());
    } else {
      EXPECT_TRUE(others[victim]->process().Signal(SIGKILL).ok());
      (void)others[victim]->process().Wait(absl::Seconds(10));
    }
    std::cout << "killed " << victim << " holding " << held.size() << " studies\n";
    return held;
  };
  // The first victim: whoever holds most.
  std::string first;
  {
    const absl::Time until = absl::Now() + absl::Seconds(10);
    size_t most = 0;
    while (most < 2 && absl::Now() < until) {
      for (const auto& [holder, studies] : testing::LiveLeases(**store)) {
        if (studies.size() > most) most = studies.size(), first = holder;
      }
      if (most < 2) absl::SleepFor(absl::Milliseconds(20));
    }
  }
  ASSERT_FALSE(first.empty());
  const std::set<std::string> orphaned = kill(first);
  // Its successor: the replica that took over one of its unfinished studies.
  std::string second;
  const absl::Time killed = absl::Now();
  while (second.empty() && absl::Now() - killed < absl::Seconds(20)) {
    for (const auto& [holder, studies] : testing::LiveLeases(**store)) {
      for (const std::string& id : orphaned) {
        if (holder != first && studies.count(id) > 0) second = holder;
      }
    }
    if (second.empty()) absl::SleepFor(absl::Milliseconds(20));
  }
  ASSERT_FALSE(second.empty()) << "no replica took over " << first << "'s studies";
  kill(second);
  std::string survivor;
  for (const char* name : {"replica-a", "replica-b", "replica-c"}) {
    if (name != first && name != second) survivor = name;
  }
  std::unique_ptr<cli::StudiesClient> client =
      survivor == "replica-a" ? std::make_unique<cli::StudiesClient>(c.coordinator()->address())
                              : std::make_unique<cli::StudiesClient>(others[survivor]->address());

  ASSERT_TRUE(WaitAllFinished(*client, ids).ok());
  for (size_t i = 0; i < ids.size(); ++i) {
    const std::string what = absl::StrCat((*specs)[i].name(), " (", ids[i], ")");
    absl::StatusOr<Outcome> o = Read(**store, *client, ids[i]);
    ASSERT_TRUE(o.ok()) << what << ": " << o.status();
    EXPECT_EQ(o->objectives, reference[i].objectives) << what;
    EXPECT_EQ(o->front, reference[i].front) << what;
    ASSERT_EQ(o->analyses.size(), reference[i].analyses.size()) << what;
    for (size_t k = 0; k < o->analyses.size(); ++k) {
      EXPECT_EQ(o->analyses[k].first, reference[i].analyses[k].first) << what;
      EXPECT_EQ(o->analyses[k].second, reference[i].analyses[k].second) << what;
    }
    absl::StatusOr<v1::Study> study = client->Get(ids[i]);
    ASSERT_TRUE(study.ok()) << study.status();
    EXPECT_EQ(study->evaluations_done(), static_cast<int64_t>(o->objectives.size())) << what;
  }
}

}  // namespace
}  // namespace sprung
