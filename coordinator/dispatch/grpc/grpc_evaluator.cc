#include "coordinator/dispatch/grpc/grpc_evaluator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "absl/synchronization/mutex.h"
#include "common/status_macros.h"
#include "coordinator/dispatch/batch_size.h"
#include "grpcpp/grpcpp.h"
#include "sprung/v1/simulator.grpc.pb.h"
#include "worker/service/convert.h"

namespace sprung::coordinator {

using Clock = std::chrono::steady_clock;

bool IsPoolTarget(const std::string& target) {
  return absl::StartsWith(target, "dns:") || absl::StartsWith(target, "ipv4:") ||
         absl::StartsWith(target, "ipv6:");
}

std::vector<std::string> ParseTargets(const std::string& list) {
  const std::string whole(absl::StripAsciiWhitespace(list));
  if (IsPoolTarget(whole)) return {whole};
  std::vector<std::string> out;
  for (absl::string_view part : absl::StrSplit(list, ',')) {
    absl::string_view t = absl::StripAsciiWhitespace(part);
    if (!t.empty()) out.emplace_back(t);
  }
  return out;
}

absl::Status GrpcEvaluatorOptions::Validate() const {
  if (targets.empty()) return absl::InvalidArgumentError("workers: no worker target given");
  for (const auto& t : targets) {
    if (IsPoolTarget(t) && targets.size() > 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "workers: '", t, "' stands for the whole pool and cannot be mixed with others"));
    }
    if (t.find(':') == std::string::npos) {
      return absl::InvalidArgumentError(absl::StrCat("workers: '", t, "' is not host:port"));
    }
  }
  if (max_in_flight_per_target < 1) {
    return absl::InvalidArgumentError("max_in_flight_per_target: must be at least 1");
  }
  if (max_in_flight_dns < 1) return absl::InvalidArgumentError("max_in_flight_dns: must be >= 1");
  if (call_deadline.count() <= 0) return absl::InvalidArgumentError("call_deadline: must be > 0");
  if (backoff_initial.count() <= 0 || backoff_max < backoff_initial) {
    return absl::InvalidArgumentError("backoff_initial/backoff_max: need 0 < initial <= max");
  }
  return absl::OkStatus();
}

namespace {

bool Retryable(const grpc::Status& s) {
  switch (s.error_code()) {
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::ABORTED:
    case grpc::StatusCode::CANCELLED:  // the worker shut down under the call
    case grpc::StatusCode::UNKNOWN:
      return true;
    default:
      return false;
  }
}

absl::Status ToAbsl(const grpc::Status& s) {
  return absl::Status(static_cast<absl::StatusCode>(s.error_code()), s.error_message());
}

}  // namespace

class GrpcEvaluator::Impl {
 public:
  explicit Impl(GrpcEvaluatorOptions options) : options_(std::move(options)) {
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(options_.max_message_bytes);
    args.SetMaxSendMessageSize(options_.max_message_bytes);
    // gRPC's own reconnect back-off grows to 120 s by default, and while it runs every call
    // on the channel fails at once with UNAVAILABLE: a worker that came back after a long
    // outage would sit unused for up to two minutes although our back-off (backoff_max)
    // tries it again much sooner. Bound the channel's back-off by ours. (Not
    // GRPC_ARG_MIN_RECONNECT_BACKOFF_MS: despite its name it is the connect timeout.)
    args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS,
                static_cast<int>(options_.backoff_initial.count()));
    args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, static_cast<int>(options_.backoff_max.count()));
    auto creds = options_.credentials ? options_.credentials : grpc::InsecureChannelCredentials();
    for (const auto& t : options_.targets) {
      grpc::ChannelArguments a = args;
      const bool pool = IsPoolTarget(t);
      if (pool) a.SetLoadBalancingPolicyName("round_robin");
      auto target = std::make_unique<Target>();
      target->name = t;
      target->channel = grpc::CreateCustomChannel(t, creds, a);
      target->stub = v1::Simulator::NewStub(target->channel);
      target->max_in_flight =
          pool ? options_.max_in_flight_dns : options_.max_in_flight_per_target;
      targets_.push_back(std::move(target));
    }
    ticker_ = std::thread([this] { Tick(); });
  }

  ~Impl() {
    {
      absl::MutexLock lock(&mu_);
      stopping_ = true;
      // Drop queued work; in-flight calls are cancelled and their callbacks drain below.
      queues_.clear();
      for (auto* rpc : in_flight_) rpc->ctx.TryCancel();
    }
    ticker_.join();
    absl::MutexLock lock(&mu_);
    mu_.Await(absl::Condition(
        +[](std::vector<Rpc*>* v) { return v->empty(); }, &in_flight_));
  }

  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& candidates,
                                                const EvaluateControl& control);

  Stats GetStats() {
    absl::MutexLock lock(&mu_);
    Stats s = stats_;
    s.in_flight = static_cast<int64_t>(in_flight_.size());
    for (const auto& [study, q] : queues_) s.queued += static_cast<int64_t>(q.size());
    s.targets = static_cast<int64_t>(targets_.size());
    const auto now = Clock::now();
    for (const auto& t : targets_) {
      if (t->consecutive_failures > 0 && now < t->retry_after) ++s.targets_backing_off;
    }
    return s;
  }

 private:
  struct Target {
    std::string name;
    std::shared_ptr<grpc::Channel> channel;
    std::unique_ptr<v1::Simulator::Stub> stub;
    int max_in_flight = 1;
    int in_flight = 0;
    int consecutive_failures = 0;
    Clock::time_point retry_after{};
    std::string last_error;
  };

  // One Evaluate() call; shared by its queued tasks and in-flight RPCs, so it outlives an
  // abandoned (cancelled) call until the last RPC returns.
  struct Call {
    std::string study;
    v1::EvaluateRequest request_template;
    std::vector<sim::Candidate> candidates;
    std::vector<Outcome> outcomes;
    size_t pending = 0;          // tasks not yet answered
    absl::Status error;          // a non-retryable failure of the job
    bool abandoned = false;
    Clock::time_point last_progress;
  };

  struct Task {
    std::shared_ptr<Call> call;
    size_t begin = 0;
    size_t end = 0;
  };

  struct Rpc {
    grpc::ClientContext ctx;
    v1::EvaluateRequest request;
    v1::EvaluateResponse response;
    Task task;
    Target* target = nullptr;
    Clock::time_point started;  // for on_call_done
  };

  void Tick();
  // Assigns queued tasks to targets with room; returns the RPCs to start (outside mu_).
  std::vector<Rpc*> Schedule() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void StartAll(const std::vector<Rpc*>& rpcs);
  void OnDone(Rpc* rpc, const grpc::Status& status);
  bool AnyTargetAvailable(Clock::time_point now) const ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  std::string LastErrors() const ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const GrpcEvaluatorOptions options_;
  std::vector<std::unique_ptr<Target>> targets_;  // fixed after construction

  absl::Mutex mu_;
  absl::CondVar changed_;
  // Queued tasks per study; served round-robin starting after `last_study_`.
  std::map<std::string, std::deque<Task>> queues_ ABSL_GUARDED_BY(mu_);
  // Mean simulation seconds per candidate of each study's last generation (automatic batch
  // sizes); forgotten all at once beyond kMaxTimedStudies studies.
  static constexpr size_t kMaxTimedStudies = 4096;
  std::map<std::string, double> seconds_per_candidate_ ABSL_GUARDED_BY(mu_);
  std::string last_study_ ABSL_GUARDED_BY(mu_);
  std::vector<Rpc*> in_flight_ ABSL_GUARDED_BY(mu_);
  Stats stats_ ABSL_GUARDED_BY(mu_);
  bool stopping_ ABSL_GUARDED_BY(mu_) = false;
  std::thread ticker_;
};

bool GrpcEvaluator::Impl::AnyTargetAvailable(Clock::time_point now) const {
  for (const auto& t : targets_) {
    if (t->in_flight < t->max_in_flight && now >= t->retry_after) return true;
  }
  return false;
}

std::string GrpcEvaluator::Impl::LastErrors() const {
  std::string out;
  for (const auto& t : targets_) {
    if (t->consecutive_failures == 0) continue;
    absl::StrAppend(&out, out.empty() ? "" : "; ", t->name, ": ", t->last_error);
  }
  return out;
}

std::vector<GrpcEvaluator::Impl::Rpc*> GrpcEvaluator::Impl::Schedule() {
  std::vector<Rpc*> out;
  if (stopping_) return out;
  const auto now = Clock::now();
  for (;;) {
    // The least loaded target that may take a batch now.
    Target* best = nullptr;
    for (const auto& t : targets_) {
      if (t->in_flight >= t->max_in_flight || now < t->retry_after) continue;
      if (best == nullptr || t->in_flight < best->in_flight) best = t.get();
    }
    if (best == nullptr) break;
    // The next study after the one served last, so studies take turns.
    auto it = queues_.upper_bound(last_study_);
    if (it == queues_.end()) it = queues_.begin();
    if (it == queues_.end()) break;
    last_study_ = it->first;
    Task task = std::move(it->second.front());
    it->second.pop_front();
    if (it->second.empty()) queues_.erase(it);
    if (task.call->abandoned || !task.call->error.ok()) continue;

    auto* rpc = new Rpc;
    rpc->request = task.call->request_template;
    for (size_t i = task.begin; i < task.end; ++i) {
      *rpc->request.add_candidates() = worker::ToProto(task.call->candidates[i]);
    }
    rpc->ctx.set_deadline(std::chrono::system_clock::now() + options_.call_deadline);
    rpc->task = std::move(task);
    rpc->target = best;
    ++best->in_flight;
    ++stats_.calls;
    in_flight_.push_back(rpc);
    out.push_back(rpc);
  }
  return out;
}

void GrpcEvaluator::Impl::StartAll(const std::vector<Rpc*>& rpcs) {
  for (Rpc* rpc : rpcs) {
    rpc->started = Clock::now();
    rpc->target->stub->async()->Evaluate(&rpc->ctx, &rpc->request, &rpc->response,
                                         [this, rpc](grpc::Status s) { OnDone(rpc, s); });
  }
}

void GrpcEvaluator::Impl::OnDone(Rpc* rpc, const grpc::Status& status) {
  if (options_.on_call_done) {
    options_.on_call_done(std::chrono::duration<double>(Clock::now() - rpc->started).count(),
                          status.ok());
  }
  std::vector<Rpc*> next;
  {
    absl::MutexLock lock(&mu_);
    Target* t = rpc->target;
    --t->in_flight;
    in_flight_.erase(std::find(in_flight_.begin(), in_flight_.end(), rpc));
    Call& call = *rpc->task.call;
    const size_t n = rpc->task.end - rpc->task.begin;
    grpc::Status s = status;
    if (s.ok() && static_cast<size_t>(rpc->response.evaluations_size()) != n) {
      s = grpc::Status(grpc::StatusCode::UNKNOWN,
                       absl::StrCat("worker answered ", rpc->response.evaluations_size(),
                                    " evaluations for ", n, " candidates"));
    }
    if (s.ok()) {
      t->consecutive_failures = 0;
      t->retry_after = Clock::time_point{};
      const std::string worker =
          rpc->response.worker().empty() ? t->name : rpc->response.worker();
      for (size_t i = 0; i < n; ++i) {
        Outcome& o = call.outcomes[rpc->task.begin + i];
        o.result = worker::ToSim(rpc->response.evaluations(static_cast<int>(i)));
        o.result.candidate_id = call.candidates[rpc->task.begin + i].id;
        o.worker = worker;
      }
      --call.pending;
      call.last_progress = Clock::now();
    } else if (Retryable(s) && !stopping_) {
      ++stats_.failures;
      ++stats_.retries;
      ++t->consecutive_failures;
      t->last_error = absl::StrCat(grpc::StatusCode(s.error_code()), " ", s.error_message());
      auto delay = options_.backoff_initial * (1 << std::min(t->consecutive_failures - 1, 16));
      t->retry_after = Clock::now() + std::min<std::chrono::milliseconds>(
                                          std::chrono::duration_cast<std::chrono::milliseconds>(
                                              delay),
                                          options_.backoff_max);
      if (!call.abandoned) queues_[call.study].push_front(std::move(rpc->task));
    } else {
      ++stats_.failures;
      if (call.error.ok()) call.error = ToAbsl(s);
    }
    next = Schedule();
    changed_.SignalAll();
  }
  delete rpc;
  StartAll(next);
}

void GrpcEvaluator::Impl::Tick() {
  for (;;) {
    std::vector<Rpc*> next;
    {
      absl::MutexLock lock(&mu_);
      if (stopping_) return;
      next = Schedule();
    }
    StartAll(next);
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
}

absl::StatusOr<std::vector<Outcome>> GrpcEvaluator::Impl::Evaluate(
    const EvaluationJob& job, const std::vector<sim::Candidate>& candidates,
    const EvaluateControl& control) {
  if (candidates.empty()) return std::vector<Outcome>{};
  auto call = std::make_shared<Call>();
  call->study = job.study_id;
  call->request_template = worker::ToProtoRequest(*job.input, {});
  call->candidates = candidates;
  call->outcomes.resize(candidates.size());
  call->last_progress = Clock::now();
  std::vector<Rpc*> start;
  {
    absl::MutexLock lock(&mu_);
    size_t batch = static_cast<size_t>(std::max(1, control.batch_size));
    if (control.batch_size <= 0) {
      int slots = 0;
      for (const auto& t : targets_) slots += t->max_in_flight;
      auto cost = seconds_per_candidate_.find(job.study_id);
      batch = static_cast<size_t>(AutoBatchSize(
          candidates.size(), slots, cost == seconds_per_candidate_.end() ? 0.0 : cost->second));
    }
    auto& q = queues_[job.study_id];
    for (size_t b = 0; b < candidates.size(); b += batch) {
      q.push_back(Task{call, b, std::min(candidates.size(), b + batch)});
      ++call->pending;
    }
    start = Schedule();
  }
  StartAll(start);

  bool waiting = false;
  absl::MutexLock lock(&mu_);
  for (;;) {
    if (call->pending == 0 || !call->error.ok()) break;
    if (control.cancelled != nullptr && control.cancelled->load()) break;
    changed_.WaitWithTimeout(&mu_, absl::Milliseconds(100));
    const auto now = Clock::now();
    const bool stuck = !AnyTargetAvailable(now) && now - call->last_progress > options_.waiting_after;
    const bool all_failing = std::all_of(targets_.begin(), targets_.end(),
                                         [](const auto& t) { return t->consecutive_failures > 0; });
    if (!waiting && stuck && all_failing && control.on_waiting) {
      waiting = true;
      const std::string why = absl::StrCat("waiting: no worker reachable (", LastErrors(), ")");
      mu_.Unlock();
      control.on_waiting(true, why);
      mu_.Lock();
    } else if (waiting && now - call->last_progress < options_.waiting_after) {
      waiting = false;
      mu_.Unlock();
      control.on_waiting(false, "workers reachable again");
      mu_.Lock();
    }
  }
  if (waiting && control.on_waiting && call->error.ok() && call->pending == 0) {
    mu_.Unlock();
    control.on_waiting(false, "workers reachable again");
    mu_.Lock();
  }
  if (!call->error.ok()) {
    call->abandoned = true;
    return call->error;
  }
  if (call->pending > 0) {
    call->abandoned = true;
    return absl::CancelledError("evaluation cancelled");
  }
  // The study's simulation time per candidate, for the next generation's automatic batches.
  double seconds = 0.0;
  int timed = 0;
  for (const Outcome& o : call->outcomes) {
    if (o.result.sim_seconds > 0.0 && std::isfinite(o.result.sim_seconds)) {
      seconds += o.result.sim_seconds;
      ++timed;
    }
  }
  if (timed > 0) {
    if (seconds_per_candidate_.size() >= kMaxTimedStudies) seconds_per_candidate_.clear();
    seconds_per_candidate_[job.study_id] = seconds / timed;
  }
  return std::move(call->outcomes);
}

absl::StatusOr<std::unique_ptr<GrpcEvaluator>> GrpcEvaluator::Create(
    GrpcEvaluatorOptions options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  return std::unique_ptr<GrpcEvaluator>(
      new GrpcEvaluator(std::make_unique<Impl>(std::move(options))));
}

GrpcEvaluator::GrpcEvaluator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GrpcEvaluator::~GrpcEvaluator() = default;

absl::StatusOr<std::vector<Outcome>> GrpcEvaluator::Evaluate(
    const EvaluationJob& job, const std::vector<sim::Candidate>& candidates,
    const EvaluateControl& control) {
  return impl_->Evaluate(job, candidates, control);
}

GrpcEvaluator::Stats GrpcEvaluator::GetStats() const { return impl_->GetStats(); }

}  // namespace sprung::coordinator
