// What fault tests check about a study: small specs that run long enough to be hurt
// mid-way, waiting for a study to reach a condition, what the database holds for it (read
// through storage::PostgresStudyStore, not through the coordinator under test) and its final
// front for exact comparison with an uninterrupted run. Thread-compatible.
#ifndef SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CHECKS_H_
#define SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CHECKS_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "cli/client/studies_client.h"
#include "sprung/v1/studies.pb.h"

namespace sprung::testing {

// examples/quarter-car-miga.yaml (10 islands x 10 per generation, batch 10) with
// `generations` generations and the road shortened to `seconds`, so one evaluation costs a
// few milliseconds and a study a few seconds on two single-threaded workers.
absl::StatusOr<v1::StudySpec> QuarterCarStudy(int generations, double seconds = 2.0);

// ZDT1 with `variables` variables (3 unless told), NSGA-II of `population` for `generations`: a
// study whose evaluations cost microseconds, so what a test measures is the coordinator, not
// the model.
v1::StudySpec ZdtStudy(const std::string& name, int population, int generations,
                       int variables = 3);

// Polls GetStudy every 20 ms until `done` holds; returns that study. DEADLINE_EXCEEDED
// (naming the last state and message) after `timeout`; a GetStudy error ends the wait.
absl::StatusOr<v1::Study> WaitForStudy(cli::StudiesClient& client, const std::string& id,
                                       const std::function<bool(const v1::Study&)>& done,
                                       absl::Duration timeout);
// Until COMPLETED, FAILED or CANCELLED.
absl::StatusOr<v1::Study> WaitUntilFinished(cli::StudiesClient& client, const std::string& id,
                                            absl::Duration timeout);
// Until at least `generation` is stored.
absl::StatusOr<v1::Study> WaitForGeneration(cli::StudiesClient& client, const std::string& id,
                                            int generation, absl::Duration timeout);

// The evaluation rows of one study as the database holds them.
struct StoredEvaluations {
  int64_t rows = 0;
  std::set<int64_t> ids;                  // distinct eval ids (rows - ids.size() duplicates)
  std::map<int, int64_t> per_generation;  // rows per generation
  std::map<int, std::set<std::string>> workers_per_generation;
  std::set<std::string> workers;          // every `worker` field seen
  int64_t failed = 0;                     // status != "ok"
};
absl::StatusOr<StoredEvaluations> ReadStoredEvaluations(const std::string& db,
                                                        const std::string& study_id);

// The study's analyses as the database holds them: (kind, JSON text) in the order saved.
absl::StatusOr<std::vector<std::pair<std::string, std::string>>> ReadStoredAnalyses(
    const std::string& db, const std::string& study_id);

// The latest front as (eval id, objectives), sorted by id.
using Front = std::vector<std::pair<int64_t, std::vector<double>>>;
absl::StatusOr<Front> FinalFront(cli::StudiesClient& client, const std::string& id);

// Creates `spec`, waits for it to complete without any fault and returns its front: the
// reference a hurt run must reproduce exactly (studies are deterministic).
absl::StatusOr<Front> UninterruptedFront(cli::StudiesClient& client, const v1::StudySpec& spec,
                                         absl::Duration timeout);

// Collects every WatchStudy event of one study on its own thread and connection, so the
// test can go on hurting the cluster. The stream ends when the study finishes or the
// coordinator goes away; Join() returns its status.
class WatchRecorder {
 public:
  WatchRecorder(const std::string& coordinator, const std::string& id, absl::Duration timeout);
  ~WatchRecorder();  // joins
  absl::Status Join();
  // REQUIRES: Join() returned.
  const std::vector<v1::ProgressEvent>& events() const { return events_; }

 private:
  std::string coordinator_;
  std::string id_;
  absl::Duration timeout_;
  std::vector<v1::ProgressEvent> events_;
  absl::Status status_;
  std::unique_ptr<std::thread> thread_;
};

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CHECKS_H_
