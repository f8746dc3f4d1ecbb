#include "worker/service/simulator_service.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "boost/asio/post.hpp"
#include "common/version/version.h"
#include "boost/asio/thread_pool.hpp"
#include "worker/service/convert.h"
#include "worker/service/grpc_status.h"
#include "worker/service/in_process.h"
#include "worker/sim/catalogue.h"

namespace sprung::worker {

// Asio's pool is a plain FIFO of handlers over N threads, which is all we need; wrapping it
// keeps Boost out of the header.
class SimulatorService::Pool {
 public:
  explicit Pool(int threads) : pool_(static_cast<std::size_t>(threads)) {}
  ~Pool() { pool_.join(); }
  template <typename F>
  void Post(F&& task) {
    boost::asio::post(pool_, std::forward<F>(task));
  }
  void Join() { pool_.join(); }

 private:
  boost::asio::thread_pool pool_;
};

// One Evaluate call in flight. gRPC keeps `request`, `response` and `context` alive until
// the reactor's Finish, which only the last task of the batch calls.
struct SimulatorService::Batch {
  grpc::CallbackServerContext* context;
  const v1::EvaluateRequest* request;
  v1::EvaluateResponse* response;
  grpc::ServerUnaryReactor* reactor;
  SharedPrepared prepared;  // set by PrepareBatch, then read-only
  // Evaluation slots are created up front so pool threads write disjoint objects and never
  // touch the repeated field's storage concurrently.
  std::vector<v1::Evaluation*> slots;
  std::atomic<int> remaining{0};
};

absl::Status SimulatorServiceOptions::Validate() const {
  if (threads < 0)
    return absl::InvalidArgumentError(absl::StrCat("threads: must be >= 0, got ", threads));
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<SimulatorService>> SimulatorService::Create(
    const SimulatorServiceOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  return std::unique_ptr<SimulatorService>(new SimulatorService(options));
}

namespace {
int ResolveThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// The catalogue, with this build's version so that a client can tell which build answered.
v1::ListModelsResponse CatalogueOfThisBuild() {
  v1::ListModelsResponse catalogue = ToProto(sim::GetCatalogue());
  const BuildVersion& b = ThisBuild();
  v1::BuildInfo* build = catalogue.mutable_build();
  build->set_program("sprung-worker");
  build->set_version(b.version);
  build->set_commit(b.commit);
  build->set_build_type(b.build_type);
  return catalogue;
}
}  // namespace

SimulatorService::SimulatorService(const SimulatorServiceOptions& options)
    : options_(options),
      worker_name_(options.worker_name),
      threads_(ResolveThreads(options.threads)),
      catalogue_(CatalogueOfThisBuild()),
      cache_(options.prepared_cache),
      pool_(std::make_unique<Pool>(threads_)) {}

SimulatorService::~SimulatorService() { Drain(); }

void SimulatorService::Drain() { pool_->Join(); }

void SimulatorService::set_worker_name(std::string name) {
  absl::MutexLock lock(&name_mu_);
  worker_name_ = std::move(name);
}

std::string SimulatorService::worker_name() const {
  absl::MutexLock lock(&name_mu_);
  return worker_name_;
}

grpc::ServerUnaryReactor* SimulatorService::Evaluate(grpc::CallbackServerContext* context,
                                                     const v1::EvaluateRequest* request,
                                                     v1::EvaluateResponse* response) {
  auto batch = std::make_shared<Batch>();
  batch->context = context;
  batch->request = request;
  batch->response = response;
  batch->reactor = context->DefaultReactor();
  // Even Prepare may be costly (road synthesis), so nothing but this hand-off runs here.
  pool_->Post([this, batch] { PrepareBatch(batch); });
  return batch->reactor;
}

void SimulatorService::PrepareBatch(const std::shared_ptr<Batch>& batch) {
  if (batch->context->IsCancelled()) {
    batch->reactor->Finish(grpc::Status::CANCELLED);
    return;
  }
  absl::StatusOr<SharedPrepared> prepared =
      GetOrPrepareRequest(cache_, *batch->request, options_.limits);
  if (!prepared.ok()) {
    batch->reactor->Finish(ToGrpcStatus(prepared.status()));
    return;
  }
  batch->prepared = *std::move(prepared);
  batch->response->set_worker(worker_name());
  const int n = batch->request->candidates_size();
  if (n == 0) {
    batch->reactor->Finish(grpc::Status::OK);
    return;
  }
  batch->slots.reserve(n);
  for (int i = 0; i < n; ++i) batch->slots.push_back(batch->response->add_evaluations());
  batch->remaining.store(n, std::memory_order_relaxed);
  // The post below publishes `prepared` and `slots` to the pool threads (asio's queue is
  // mutex-protected, which orders these writes before the tasks read them).
  for (int i = 0; i < n; ++i) pool_->Post([this, batch, i] { RunCandidate(batch, i); });
}

void SimulatorService::RunCandidate(const std::shared_ptr<Batch>& batch, int index) {
  const v1::Candidate& candidate = batch->request->candidates(index);
  v1::Evaluation* slot = batch->slots[index];
  if (batch->context->IsCancelled()) {
    // Nobody will read the answer; skip the work but keep the slot well-formed.
    slot->set_candidate_id(candidate.id());
    slot->set_status(v1::Evaluation::FAILED);
    slot->set_message("call cancelled before this candidate ran");
  } else {
    *slot = EvaluateCandidate(*batch->prepared, candidate);
  }
  // acq_rel: the task that brings the count to zero sees every other task's slot writes.
  if (batch->remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    batch->reactor->Finish(batch->context->IsCancelled() ? grpc::Status::CANCELLED
                                                         : grpc::Status::OK);
  }
}

grpc::ServerUnaryReactor* SimulatorService::ListModels(grpc::CallbackServerContext* context,
                                                       const v1::ListModelsRequest* request,
                                                       v1::ListModelsResponse* response) {
  // A copy of a few kilobytes: cheap enough for a callback thread.
  *response = catalogue_;
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

}  // namespace sprung::worker
