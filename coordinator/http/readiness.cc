#include "coordinator/http/readiness.h"

#include <algorithm>

#include "common/version/version.h"
#include "coordinator/dispatch/grpc/grpc_evaluator.h"
#include "sprung/v1/simulator.grpc.pb.h"

namespace sprung::http {

namespace {

const char* StateName(grpc_connectivity_state s) {
  switch (s) {
    case GRPC_CHANNEL_IDLE:
      return "IDLE";
    case GRPC_CHANNEL_CONNECTING:
      return "CONNECTING";
    case GRPC_CHANNEL_READY:
      return "READY";
    case GRPC_CHANNEL_TRANSIENT_FAILURE:
      return "TRANSIENT_FAILURE";
    case GRPC_CHANNEL_SHUTDOWN:
      return "SHUTDOWN";
  }
  return "UNKNOWN";
}

// The id no study can have (ids are generated without '/'), so the lookup is a pure
// round trip.
constexpr char kProbeStudyId[] = "readyz/probe";

// "sprung-worker 0.1.0 (commit ..., RelWithDebInfo)" from the worker's ListModels, or "".
std::string WorkerBuild(const std::shared_ptr<grpc::Channel>& channel,
                        std::chrono::system_clock::time_point deadline) {
  auto stub = v1::Simulator::NewStub(channel);
  grpc::ClientContext ctx;
  ctx.set_deadline(std::max(deadline, std::chrono::system_clock::now() +
                                          std::chrono::milliseconds(200)));
  v1::ListModelsResponse catalogue;
  if (!stub->ListModels(&ctx, v1::ListModelsRequest(), &catalogue).ok() ||
      !catalogue.has_build()) {
    return "";
  }
  const v1::BuildInfo& b = catalogue.build();
  return VersionLine(b.program(), {b.version(), b.commit(), b.build_type()});
}

}  // namespace

nlohmann::json Readiness::ToJson() const {
  nlohmann::json w = nlohmann::json::array();
  for (const auto& x : workers) {
    w.push_back({{"target", x.target},
                 {"connected", x.connected},
                 {"state", x.state},
                 {"build", x.build}});
  }
  return {{"ready", ready},
          {"database", {{"ok", database_ok}, {"error", database_error}}},
          {"workers", w}};
}

ReadinessProbe::ReadinessProbe(storage::StudyStore* store, std::vector<std::string> worker_targets,
                               ReadinessOptions options)
    : store_(store), options_(std::move(options)) {
  auto creds = options_.credentials ? options_.credentials : grpc::InsecureChannelCredentials();
  for (const auto& t : worker_targets) {
    grpc::ChannelArguments args;
    if (coordinator::IsPoolTarget(t)) args.SetLoadBalancingPolicyName("round_robin");
    // Reconnect promptly after an outage so /readyz turns ready soon after a worker returns.
    args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 1000);
    targets_.push_back({t, grpc::CreateCustomChannel(t, creds, args)});
  }
}

Readiness ReadinessProbe::Check() {
  absl::MutexLock lock(&mu_);
  const auto now = std::chrono::steady_clock::now();
  if (!have_cached_ || now - cached_at_ >= options_.cache_for) {
    cached_ = Probe();
    cached_at_ = std::chrono::steady_clock::now();
    have_cached_ = true;
  }
  return cached_;
}

Readiness ReadinessProbe::Probe() {
  Readiness r;
  auto study = store_->GetStudy(kProbeStudyId);
  r.database_ok = study.ok() || absl::IsNotFound(study.status());
  if (!r.database_ok) r.database_error = std::string(study.status().message());
  const auto deadline = std::chrono::system_clock::now() + options_.worker_wait;
  for (const auto& t : targets_) {
    grpc_connectivity_state s = t.channel->GetState(/*try_to_connect=*/true);
    while (s != GRPC_CHANNEL_READY && t.channel->WaitForStateChange(s, deadline)) {
      s = t.channel->GetState(true);
    }
    r.workers.push_back({t.name, s == GRPC_CHANNEL_READY, StateName(s),
                         s == GRPC_CHANNEL_READY ? WorkerBuild(t.channel, deadline) : ""});
  }
  bool any_worker = false;
  for (const auto& w : r.workers) any_worker = any_worker || w.connected;
  r.ready = r.database_ok && any_worker;
  return r;
}

}  // namespace sprung::http
