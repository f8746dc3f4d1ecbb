// Evaluations per second of the quarter car on one core, in-process and through one real
// sprung-worker (--threads 1) in batches of 1, 8 and 64.
//
// Load case: 10 s of ISO 8608 class C road at 20 m/s, outputs at 1 kHz; metrics: RMS of
// body_acc and the body_acc PSD integrated over 0.5-4, 4-8 and 8-20 Hz (the body-bounce band,
// the band of highest human sensitivity to vertical vibration in ISO 2631, and the wheel-hop
// region up to 20 Hz).
//
// A quick micro-benchmark for local checks; the recorded figures come from scripts/bench
// (bench/sprung_bench_suite) and live in docs/performance.md.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "benchmark/benchmark.h"
#include "grpcpp/grpcpp.h"
#include "sprung/v1/simulator.grpc.pb.h"
#include "tests/support/worker_process.h"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"
#include "worker/sim/evaluate.h"

namespace sprung {
namespace {

v1::EvaluateRequest QuarterCarRoadRequest(int candidates) {
  v1::EvaluateRequest request;
  request.mutable_model()->set_topology("quarter_car");
  v1::Scenario* road = request.add_scenarios();
  road->set_name("road");
  road->set_duration(10.0);
  road->set_sample_rate(1000.0);
  road->set_speed(20.0);
  road->mutable_excitation()->set_type("iso8608");
  road->mutable_excitation()->set_road_class("C");
  v1::Metric* rms = request.add_metrics();
  rms->set_output("body_acc");
  rms->set_kind("rms");
  for (auto [low, high] : {std::pair{0.5, 4.0}, {4.0, 8.0}, {8.0, 20.0}}) {
    v1::Metric* band = request.add_metrics();
    band->set_output("body_acc");
    band->set_kind("psd_band");
    band->set_f_low(low);
    band->set_f_high(high);
    band->set_name(absl::StrCat("body_acc_psd_", low, "_", high));
  }
  for (int i = 0; i < candidates; ++i) {
    v1::Candidate* c = request.add_candidates();
    c->set_id(std::to_string(i));
    (*c->mutable_parameters())["ks"] = 20000.0 + 100.0 * i;
    (*c->mutable_parameters())["cs"] = 1500.0 + 10.0 * i;
  }
  return request;
}

// Candidates only: the request is prepared once, as a worker does per batch.
void BM_InProcessEvaluate(benchmark::State& state) {
  const v1::EvaluateRequest request = QuarterCarRoadRequest(1);
  auto prepared = sim::Prepare(worker::ToSimInput(request));
  if (!prepared.ok()) {
    state.SkipWithError(std::string(prepared.status().message()).c_str());
    return;
  }
  const sim::Candidate candidate = worker::ToSim(request.candidates(0));
  for (auto _ : state) {
    sim::CandidateResult result = (*prepared)->Evaluate(candidate);
    if (result.status != sim::EvaluationStatus::kOk) {
      state.SkipWithError(result.message.c_str());
      return;
    }
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InProcessEvaluate)->Unit(benchmark::kMillisecond);

// Prepare alone (road synthesis, validation): the per-batch overhead.
void BM_InProcessPrepare(benchmark::State& state) {
  const sim::EvaluateInput input = worker::ToSimInput(QuarterCarRoadRequest(0));
  for (auto _ : state) {
    auto prepared = sim::Prepare(input);
    benchmark::DoNotOptimize(prepared);
  }
}
BENCHMARK(BM_InProcessPrepare)->Unit(benchmark::kMillisecond);

// One worker process for every batch size; started on first use like the tests do.
testing::WorkerProcess* Worker(std::string* error) {
  static std::unique_ptr<testing::WorkerProcess> worker;
  static std::string start_error;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (std::getenv("SPRUNG_BUILD_DIR") == nullptr) {
      // bench/sprung_bench -> the build dir is its parent's parent.
      const auto build =
          std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path();
      setenv("SPRUNG_BUILD_DIR", build.c_str(), 0);
    }
    testing::WorkerProcessOptions options;
    options.threads = 1;
    auto started = testing::WorkerProcess::Start(options);
    if (started.ok()) {
      worker = *std::move(started);
    } else {
      start_error = std::string(started.status().message());
    }
  }
  *error = start_error;
  return worker.get();
}

void BM_WorkerEvaluate(benchmark::State& state) {
  std::string error;
  testing::WorkerProcess* worker = Worker(&error);
  if (worker == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  auto stub = v1::Simulator::NewStub(
      grpc::CreateChannel(worker->address(), grpc::InsecureChannelCredentials()));
  const int batch = static_cast<int>(state.range(0));
  const v1::EvaluateRequest request = QuarterCarRoadRequest(batch);
  for (auto _ : state) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(5));
    v1::EvaluateResponse response;
    const grpc::Status status = stub->Evaluate(&context, request, &response);
    if (!status.ok() || response.evaluations_size() != batch) {
      state.SkipWithError(status.error_message().c_str());
      return;
    }
  }
  state.SetItemsProcessed(state.iterations() * batch);
}
BENCHMARK(BM_WorkerEvaluate)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sprung

BENCHMARK_MAIN();
