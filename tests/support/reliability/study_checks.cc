#include "tests/support/reliability/study_checks.h"

#include <algorithm>
#include <memory>
#include <thread>

#include "absl/strings/str_cat.h"
#include "cli/client/proto_file.h"
#include "common/status_macros.h"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/binaries.h"

namespace sprung::testing {

absl::StatusOr<v1::StudySpec> QuarterCarStudy(int generations, double seconds) {
  SPRUNG_ASSIGN_OR_RETURN(auto src, SourceDir());
  v1::StudySpec spec;
  SPRUNG_RETURN_IF_ERROR(cli::ReadMessageFile(src + "/examples/quarter-car-miga.yaml", &spec));
  spec.mutable_algorithm()->mutable_miga()->set_generations(generations);
  for (auto& scenario : *spec.mutable_scenarios()) scenario.set_duration(seconds);
  return spec;
}

v1::StudySpec ZdtStudy(const std::string& name, int population, int generations,
                       int variables) {
  v1::StudySpec spec;
  spec.set_name(name);
  spec.mutable_model()->set_topology("zdt1");
  (*spec.mutable_model()->mutable_parameters())["n"] = variables;
  for (int i = 1; i <= variables; ++i) {
    auto* v = spec.add_variables();
    v->set_name(absl::StrCat("x", i));
    v->set_lower(0);
    v->set_upper(1);
  }
  for (const char* f : {"f1", "f2"}) {
    auto* o = spec.add_objectives();
    o->set_name(f);
    o->mutable_metric()->set_output(f);
    o->mutable_metric()->set_kind("value");
  }
  spec.mutable_algorithm()->mutable_nsga2()->set_population_size(population);
  spec.mutable_algorithm()->mutable_nsga2()->set_generations(generations);
  return spec;
}

absl::StatusOr<v1::Study> WaitForStudy(cli::StudiesClient& client, const std::string& id,
                                       const std::function<bool(const v1::Study&)>& done,
                                       absl::Duration timeout) {
  const absl::Time until = absl::Now() + timeout;
  v1::Study last;
  for (;;) {
    SPRUNG_ASSIGN_OR_RETURN(auto study, client.Get(id));
    if (done(study)) return study;
    last = std::move(study);
    if (absl::Now() > until) break;
    absl::SleepFor(absl::Milliseconds(20));
  }
  return absl::DeadlineExceededError(
      absl::StrCat("study ", id, " still ", v1::StudyState_Name(last.state()), " (",
                   last.message(), ") at generation ", last.generation(), " after ",
                   absl::FormatDuration(timeout)));
}

absl::StatusOr<v1::Study> WaitUntilFinished(cli::StudiesClient& client, const std::string& id,
                                            absl::Duration timeout) {
  return WaitForStudy(
      client, id,
      [](const v1::Study& s) {
        return s.state() == v1::COMPLETED || s.state() == v1::FAILED ||
               s.state() == v1::CANCELLED;
      },
      timeout);
}

absl::StatusOr<v1::Study> WaitForGeneration(cli::StudiesClient& client, const std::string& id,
                                            int generation, absl::Duration timeout) {
  return WaitForStudy(
      client, id, [generation](const v1::Study& s) { return s.generation() >= generation; },
      timeout);
}

namespace {

// A store of its own: the test reads what is committed, not what the coordinator says.
absl::StatusOr<std::unique_ptr<storage::PostgresStudyStore>> OwnStore(const std::string& db) {
  storage::PostgresStudyStore::Options options;
  options.pool_size = 1;
  return storage::PostgresStudyStore::Connect(db, options);
}

}  // namespace

absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ReadStoredAnalyses(
    const std::string& db, const std::string& study_id) {
  SPRUNG_ASSIGN_OR_RETURN(auto store, OwnStore(db));
  return store->ListAnalyses(study_id);
}

absl::StatusOr<StoredEvaluations> ReadStoredEvaluations(const std::string& db,
                                                        const std::string& study_id) {
  SPRUNG_ASSIGN_OR_RETURN(auto store, OwnStore(db));
  StoredEvaluations out;
  storage::EvaluationFilter filter;
  filter.limit = 5000;
  for (;;) {
    SPRUNG_ASSIGN_OR_RETURN(auto page, store->ListEvaluations(study_id, filter));
    for (const auto& e : page) {
      ++out.rows;
      out.ids.insert(e.eval_id);
      ++out.per_generation[e.generation];
      out.workers_per_generation[e.generation].insert(e.worker);
      out.workers.insert(e.worker);
      if (e.status != "ok") ++out.failed;
    }
    if (static_cast<int64_t>(page.size()) < filter.limit) break;
    filter.after_eval_id = page.back().eval_id;
  }
  return out;
}

absl::StatusOr<Front> FinalFront(cli::StudiesClient& client, const std::string& id) {
  SPRUNG_ASSIGN_OR_RETURN(auto front, client.Front(id));
  Front out;
  for (const auto& p : front.points()) {
    out.emplace_back(p.eval_id(),
                     std::vector<double>(p.objectives().begin(), p.objectives().end()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

absl::StatusOr<Front> UninterruptedFront(cli::StudiesClient& client, const v1::StudySpec& spec,
                                         absl::Duration timeout) {
  SPRUNG_ASSIGN_OR_RETURN(auto study, client.Create(spec));
  SPRUNG_ASSIGN_OR_RETURN(auto done, WaitUntilFinished(client, study.id(), timeout));
  if (done.state() != v1::COMPLETED) {
    return absl::InternalError(absl::StrCat(
        "the reference run ended ", v1::StudyState_Name(done.state()), ": ", done.message()));
  }
  return FinalFront(client, study.id());
}

WatchRecorder::WatchRecorder(const std::string& coordinator, const std::string& id,
                             absl::Duration timeout)
    : coordinator_(coordinator), id_(id), timeout_(timeout) {
  thread_ = std::make_unique<std::thread>([this] {
    cli::StudiesClient client(coordinator_);
    status_ = client.Watch(id_, timeout_,
                           [this](const v1::ProgressEvent& e) { events_.push_back(e); });
  });
}

WatchRecorder::~WatchRecorder() { (void)Join(); }

absl::Status WatchRecorder::Join() {
  if (thread_ != nullptr && thread_->joinable()) thread_->join();
  return status_;
}

}  // namespace sprung::testing
