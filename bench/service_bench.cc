// Section "Service overhead": one generation of a quarter-car study evaluated by the
// InProcessEvaluator on 2 threads and by the GrpcEvaluator over two local sprung-worker
// processes (--threads 1 each, so both sides use two cores), batch sizes 1 to 256, measured
// alternately in the same run; then where the difference goes.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "common/status_macros.h"
#include "coordinator/dispatch/grpc/grpc_evaluator.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "grpcpp/grpcpp.h"
#include "sprung/v1/simulator.grpc.pb.h"
#include "tests/support/worker_process.h"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"

namespace sprung::bench {
namespace {

using coordinator::EvaluateControl;
using coordinator::EvaluationJob;
using coordinator::Evaluator;

struct Workers {
  std::vector<std::unique_ptr<testing::WorkerProcess>> processes;
  std::unique_ptr<coordinator::GrpcEvaluator> evaluator;
};

// Two workers with one simulation thread each; extra flags for every worker.
absl::StatusOr<Workers> StartWorkers(int count, const std::vector<std::string>& extra) {
  Workers w;
  coordinator::GrpcEvaluatorOptions options;
  for (int i = 0; i < count; ++i) {
    testing::WorkerProcessOptions o;
    o.threads = 1;
    o.extra_args = extra;
    SPRUNG_ASSIGN_OR_RETURN(auto started, testing::WorkerProcess::Start(o));
    options.targets.push_back(started->address());
    w.processes.push_back(std::move(started));
  }
  SPRUNG_ASSIGN_OR_RETURN(auto evaluator, coordinator::GrpcEvaluator::Create(options));
  w.evaluator = std::move(evaluator);
  return w;
}

// CPU seconds (user + system) a process has used so far, from /proc/PID/stat.
double ProcessCpuSeconds(pid_t pid) {
  std::ifstream stat(absl::StrCat("/proc/", pid, "/stat"));
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the command name, which is in parentheses and may contain blanks.
  std::istringstream rest(text.substr(text.rfind(')') + 2));
  std::string field;
  double utime = 0.0, stime = 0.0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// CPU seconds of this process and the given workers together.
double CpuOf(const std::vector<pid_t>& workers) {
  double total = ProcessCpuSeconds(getpid());
  for (pid_t p : workers) total += ProcessCpuSeconds(p);
  return total;
}

// Wall seconds for one Evaluate of every candidate; NAN when a candidate failed. *cpu: the
// CPU seconds this process and `workers` spent meanwhile.
double TimeGeneration(Evaluator& evaluator, const EvaluationJob& job,
                      const std::vector<sim::Candidate>& candidates, int batch,
                      const std::vector<pid_t>& workers = {}, double* cpu = nullptr) {
  const double cpu_before = cpu != nullptr ? CpuOf(workers) : 0.0;
  EvaluateControl control;
  control.batch_size = batch;
  bool ok = true;
  const double t = TimeSeconds([&] {
    auto out = evaluator.Evaluate(job, candidates, control);
    ok = out.ok() && out->size() == candidates.size();
    if (ok) {
      for (const auto& o : *out) ok = ok && o.result.status == sim::EvaluationStatus::kOk;
    }
  });
  if (cpu != nullptr) *cpu = CpuOf(workers) - cpu_before;
  return ok ? t : NAN;
}

}  // namespace

void RunServiceSection(const SuiteOptions& options) {
  // Large enough that the in-process generation takes about 0.3 s at today's simulation speed
  // (512 took 20 ms once exact steps and shared inputs made this request 100 times cheaper,
  // below the resolution of the CPU-time ratio).
  const int generation = options.quick ? 512 : 8192;
  const int runs = options.quick ? 1 : 3;
  const double duration = 1.0;
  const v1::EvaluateRequest request =
      RoadRequest("quarter_car", duration, 500.0, generation, "body_acc", {"ks", "cs"});
  EvaluationJob job;
  job.study_id = "bench";
  job.input = std::make_shared<const sim::EvaluateInput>(worker::ToSimInput(request));
  const std::vector<sim::Candidate> candidates = worker::ToSimCandidates(request);

  auto cached = StartWorkers(2, {});
  auto uncached = StartWorkers(2, {"--prepared-cache-entries", "0"});
  if (!cached.ok() || !uncached.ok()) {
    std::cout << "Service section skipped: workers did not start ("
              << (cached.ok() ? uncached.status() : cached.status()) << ").\n\n";
    return;
  }
  coordinator::InProcessEvaluator in_process(2);
  // 0: the evaluator's automatic size (coordinator/dispatch/batch_size.h), learnt from the
  // warm-up generation's simulation times.
  const std::vector<int> batches = options.quick
                                       ? std::vector<int>{0, 1, 8, 32, 64}
                                       : std::vector<int>{0, 1, 2, 4, 8, 16, 32, 64, 128, 256};
  const std::vector<int> before_batches = {1, 8, 32};
  // Warm-up: connections, the workers' caches, page faults.
  TimeGeneration(*cached->evaluator, job, candidates, 64);
  TimeGeneration(*uncached->evaluator, job, candidates, 64);
  TimeGeneration(in_process, job, candidates, 64);

  std::vector<pid_t> cached_pids;
  for (const auto& p : cached->processes) cached_pids.push_back(p->process().pid());
  std::vector<double> local;
  std::map<int, std::vector<double>> remote, remote_uncached, ratio, ratio_uncached, cpu_ratio;
  for (int r = 0; r < runs; ++r) {
    Progress(absl::StrCat("service: run ", r + 1, " of ", runs));
    for (int b : batches) {
      // The in-process reference next to every gRPC figure, so each ratio is of neighbours.
      double cpu_local = 0.0, cpu_remote = 0.0;
      const double t_local = TimeGeneration(in_process, job, candidates, b, {}, &cpu_local);
      const double t_remote =
          TimeGeneration(*cached->evaluator, job, candidates, b, cached_pids, &cpu_remote);
      local.push_back(t_local);
      remote[b].push_back(t_remote);
      ratio[b].push_back(t_local / t_remote);
      cpu_ratio[b].push_back(cpu_local / cpu_remote);
      if (std::find(before_batches.begin(), before_batches.end(), b) != before_batches.end()) {
        const double t_before = TimeGeneration(*uncached->evaluator, job, candidates, b);
        remote_uncached[b].push_back(t_before);
        ratio_uncached[b].push_back(t_local / t_before);
      }
    }
  }
  const double local_rate = generation / Median(local);

  std::cout << "### Service overhead: two workers over gRPC against two in-process threads\n\n"
            << absl::StrFormat(
                   "One generation of %d quarter-car candidates (1 s of class C road at 20 m/s, "
                   "outputs at 500 Hz, RMS of body_acc; each candidate varies ks and cs), "
                   "evaluated by `InProcessEvaluator(2)` and by `GrpcEvaluator` over two "
                   "`sprung-worker --threads 1` processes on loopback (2 batches in flight per "
                   "worker). Each gRPC figure is timed right after an in-process one; the ratio "
                   "is the median of those neighbour ratios over %d runs. In-process: %.0f "
                   "evaluations/s (median).\n\n",
                   generation, runs, local_rate);
  std::vector<std::vector<std::string>> rows;
  for (int b : batches) {
    const bool has_before = remote_uncached.count(b) > 0;
    rows.push_back({b == 0 ? "auto" : std::to_string(b), Fixed(generation / Median(remote[b]), 0),
                    Fixed(Median(ratio[b]), 3), Fixed(Median(cpu_ratio[b]), 3),
                    has_before ? Fixed(generation / Median(remote_uncached[b]), 0) : "",
                    has_before ? Fixed(Median(ratio_uncached[b]), 3) : ""});
  }
  PrintTable({"batch", "gRPC evaluations/s", "gRPC / in-process (wall)",
              "in-process / gRPC CPU (all processes)",
              "without prepared cache: evaluations/s", "ratio"},
             rows);
  std::cout << "Wall-clock ratios above 1 at small batches are the shared machine's scheduler, "
               "not the service: worker threads that sleep between calls are favoured when "
               "they wake over threads that never sleep. The CPU ratio (core-seconds the "
               "in-process evaluator used for the generation over those of this process and "
               "both workers together) is the efficiency that load cannot fake.\n\n";
  double worst_from_32 = 1e9, worst_cpu_from_32 = 1e9;
  for (int b : batches) {
    if (b >= 32) worst_from_32 = std::min(worst_from_32, Median(ratio[b]));
    if (b >= 32) worst_cpu_from_32 = std::min(worst_cpu_from_32, Median(cpu_ratio[b]));
  }
  RecordTarget("Two gRPC workers vs two in-process threads, batches >= 32 (worst, wall)",
               ">= 0.90", worst_from_32, 0.90, true, 3);
  RecordTarget("The same, CPU efficiency (in-process core-s / gRPC core-s, worst)", ">= 0.90",
               worst_cpu_from_32, 0.90, true, 3);
  RecordTarget("The same with automatic batches (wall)", ">= 0.90", Median(ratio[0]), 0.90, true,
               3);

  // Where the rest goes, per batch of 32: encoding and decoding both ways, and the round trip
  // of an empty call (channel, HTTP/2, the worker's hand-off to its pool and back).
  const int b = 32;
  std::vector<sim::Candidate> batch_candidates(candidates.begin(), candidates.begin() + b);
  v1::EvaluateRequest batch_request = worker::ToProtoRequest(*job.input, batch_candidates);
  absl::StatusOr<v1::EvaluateResponse> batch_response = worker::EvaluateInProcess(batch_request);
  std::vector<double> codec;
  for (int i = 0; i < 200; ++i) {
    codec.push_back(TimeSeconds([&] {
      v1::EvaluateRequest built = worker::ToProtoRequest(*job.input, batch_candidates);
      std::string wire = built.SerializeAsString();
      v1::EvaluateRequest parsed;
      parsed.ParseFromString(wire);
      sim::EvaluateInput input = worker::ToSimInput(parsed);
      std::vector<sim::Candidate> back = worker::ToSimCandidates(parsed);
      std::string out = batch_response.ok() ? batch_response->SerializeAsString() : "";
      v1::EvaluateResponse response;
      response.ParseFromString(out);
      for (const v1::Evaluation& e : response.evaluations()) (void)worker::ToSim(e);
    }));
  }
  auto stub = v1::Simulator::NewStub(grpc::CreateChannel(cached->processes[0]->address(),
                                                         grpc::InsecureChannelCredentials()));
  v1::EvaluateRequest empty = batch_request;
  empty.clear_candidates();
  std::vector<double> rtt;
  for (int i = 0; i < 300; ++i) {
    rtt.push_back(TimeSeconds([&] {
      grpc::ClientContext context;
      v1::EvaluateResponse response;
      (void)stub->Evaluate(&context, empty, &response);
    }));
  }
  const double per_eval_local = 2.0 / local_rate;  // core-seconds per evaluation in-process
  const double batch_compute = b * per_eval_local;
  const double remote_batch = 2.0 * Median(remote[b]) / (generation / b);  // core-s per batch
  const double codec_s = Median(codec), rtt_s = Median(rtt);
  const double rest = remote_batch - batch_compute - codec_s - rtt_s;
  std::cout << absl::StrFormat(
      "Where the time of a batch of %d goes (core-milliseconds, medians): simulation %.2f "
      "(from the in-process rate); protobuf building, encoding and decoding of the request and "
      "the response, both sides, %.3f; an empty Evaluate round trip on loopback (gRPC, HTTP/2, "
      "the worker's hand-off to its pool, a prepared-cache hit) %.3f; a batch through gRPC "
      "costs %.2f in all, which leaves %.2f (%s). The database is not on this path: the study "
      "runner commits a generation after evaluating it (sections Coordinator and Storage).\n\n",
      b, batch_compute * 1e3, codec_s * 1e3, rtt_s * 1e3, remote_batch * 1e3, rest * 1e3,
      rest > 0 ? "scheduling: the last batches of a generation leave a worker idle, thread "
                 "wake-ups, and the load of the shared machine"
               : "negative: the two evaluators differ by less than the run-to-run noise");
}

}  // namespace sprung::bench
