// Readiness of the coordinator, as /readyz reports it: ready when the database answers and
// at least one worker target is connected.
//
//   database: a lookup of a study id that cannot exist answers (NOT_FOUND counts as an
//     answer) within the store's own timeouts;
//   workers: for each target of --workers, a gRPC channel of its own (not the dispatcher's,
//     so probing never disturbs work) reaches the READY connectivity state within
//     `worker_wait`. A dns:/// or ipv4: pool target is one channel that is READY as soon as
//     any address behind it is. A connected target is asked for its build (ListModels, within
//     the same wait): "sprung-worker 0.1.0 (commit 6e3e486a1b2c, RelWithDebInfo)", or empty.
//
// Results are cached for `cache_for`, so a probe storm costs one round of checks.
// Thread-safe.
#ifndef SPRUNG_COORDINATOR_HTTP_READINESS_H_
#define SPRUNG_COORDINATOR_HTTP_READINESS_H_

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "grpcpp/grpcpp.h"
#include "nlohmann/json.hpp"
#include "storage/study_store.h"

namespace sprung::http {

struct ReadinessOptions {
  std::chrono::milliseconds worker_wait{1000};
  std::chrono::milliseconds cache_for{1000};
  // Channel credentials for the probes (insecure when null), as the dispatcher's.
  std::shared_ptr<grpc::ChannelCredentials> credentials;
};

struct Readiness {
  bool ready = false;
  bool database_ok = false;
  std::string database_error;
  struct Worker {
    std::string target;
    bool connected = false;
    std::string state;  // "READY", "CONNECTING", "TRANSIENT_FAILURE", ...
    std::string build;  // what the worker says it is (one replica of a pool); "" unknown
  };
  std::vector<Worker> workers;
  // {"ready", "database": {"ok", "error"}, "workers": [{"target", "connected", "state"}]}
  nlohmann::json ToJson() const;
};

class ReadinessProbe {
 public:
  // `store` is borrowed and must outlive the probe.
  ReadinessProbe(storage::StudyStore* store, std::vector<std::string> worker_targets,
                 ReadinessOptions options = {});

  Readiness Check();

 private:
  Readiness Probe();

  storage::StudyStore* store_;
  ReadinessOptions options_;
  struct Target {
    std::string name;
    std::shared_ptr<grpc::Channel> channel;
  };
  std::vector<Target> targets_;
  absl::Mutex mu_;  // one probe at a time; others wait and take its result
  Readiness cached_ ABSL_GUARDED_BY(mu_);
  std::chrono::steady_clock::time_point cached_at_ ABSL_GUARDED_BY(mu_){};
  bool have_cached_ ABSL_GUARDED_BY(mu_) = false;
};

}  // namespace sprung::http

#endif  // SPRUNG_COORDINATOR_HTTP_READINESS_H_
