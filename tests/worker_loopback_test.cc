// A real sprung-worker process on a loopback port, driven over gRPC: the catalogue, batch
// results equal to in-process evaluation, per-candidate failures, malformed requests,
// health, and a clean SIGTERM shutdown.
#include <signal.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "sprung/v1/simulator.grpc.pb.h"
#include "tests/support/health_client.h"
#include "tests/support/worker_process.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"

namespace sprung {
namespace {

using ::testing::HasSubstr;

// 2 s of ISO 8608 class C road at 20 m/s sampled at 500 Hz: long enough for a stable RMS,
// short enough for a shared CI machine.
v1::EvaluateRequest QuarterCarRequest(int candidates) {
  v1::EvaluateRequest request;
  request.mutable_model()->set_topology("quarter_car");
  v1::Scenario* road = request.add_scenarios();
  road->set_name("road");
  road->set_duration(2.0);
  road->set_sample_rate(500.0);
  road->set_speed(20.0);
  road->mutable_excitation()->set_type("iso8608");
  road->mutable_excitation()->set_road_class("C");
  for (const char* output : {"body_acc", "susp_travel", "tyre_force"}) {
    v1::Metric* metric = request.add_metrics();
    metric->set_output(output);
    metric->set_kind("rms");
  }
  v1::Metric* band = request.add_metrics();
  band->set_output("body_acc");
  band->set_kind("psd_band");
  band->set_f_low(4.0);
  band->set_f_high(8.0);
  for (int i = 0; i < candidates; ++i) {
    v1::Candidate* candidate = request.add_candidates();
    candidate->set_id("c" + std::to_string(i));
    (*candidate->mutable_parameters())["ks"] = 20000.0 + 5000.0 * i;
    (*candidate->mutable_parameters())["cs"] = 1500.0 + 400.0 * i;
  }
  return request;
}

class WorkerLoopback : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::WorkerProcessOptions options;
    options.threads = 2;  // so candidates of one batch really run on different threads
    absl::StatusOr<std::unique_ptr<testing::WorkerProcess>> worker =
        testing::WorkerProcess::Start(options);
    ASSERT_TRUE(worker.ok()) << "cannot start sprung-worker: " << worker.status();
    worker_ = *std::move(worker);
    stub_ = v1::Simulator::NewStub(
        grpc::CreateChannel(worker_->address(), grpc::InsecureChannelCredentials()));
  }

  // Every call has a deadline, so a hung worker fails the test instead of hanging ctest.
  static void SetDeadline(grpc::ClientContext* context) {
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  }

  grpc::Status Evaluate(const v1::EvaluateRequest& request, v1::EvaluateResponse* response) {
    grpc::ClientContext context;
    SetDeadline(&context);
    return stub_->Evaluate(&context, request, response);
  }

  std::unique_ptr<testing::WorkerProcess> worker_;
  std::unique_ptr<v1::Simulator::Stub> stub_;
};

TEST_F(WorkerLoopback, ListModelsNamesQuarterCarAndHalfCar) {
  grpc::ClientContext context;
  SetDeadline(&context);
  v1::ListModelsResponse response;
  const grpc::Status status = stub_->ListModels(&context, v1::ListModelsRequest(), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  std::vector<std::string> names;
  for (const v1::ModelInfo& model : response.models()) names.push_back(model.name());
  EXPECT_THAT(names, ::testing::IsSupersetOf({"quarter_car", "half_car"}));
  EXPECT_GT(response.excitation_types_size(), 0);
  EXPECT_GT(response.metric_kinds_size(), 0);
}

TEST_F(WorkerLoopback, BatchMetricsEqualInProcessEvaluation) {
  const v1::EvaluateRequest request = QuarterCarRequest(5);
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(response.evaluations_size(), request.candidates_size());
  EXPECT_EQ(response.worker(), worker_->address());

  auto prepared = sim::Prepare(worker::ToSimInput(request));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  for (int i = 0; i < request.candidates_size(); ++i) {
    const v1::Evaluation& remote = response.evaluations(i);
    const sim::CandidateResult local = (*prepared)->Evaluate(worker::ToSim(request.candidates(i)));
    SCOPED_TRACE(request.candidates(i).id());
    EXPECT_EQ(remote.candidate_id(), request.candidates(i).id());  // request order
    ASSERT_EQ(remote.status(), v1::Evaluation::OK) << remote.message();
    ASSERT_EQ(local.status, sim::EvaluationStatus::kOk) << local.message;
    ASSERT_EQ(static_cast<std::size_t>(remote.metrics_size()), local.metrics.size());
    for (const auto& [name, value] : local.metrics) {
      ASSERT_TRUE(remote.metrics().contains(name)) << name;
      EXPECT_DOUBLE_EQ(remote.metrics().at(name), value) << name;
      EXPECT_GT(value, 0.0) << name;  // a rough road moves everything
    }
  }
}

TEST_F(WorkerLoopback, NegativeMassFailsOnlyThatCandidate) {
  v1::EvaluateRequest request = QuarterCarRequest(3);
  (*request.mutable_candidates(1)->mutable_parameters())["ms"] = -5.0;
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(request, &response);
  ASSERT_TRUE(status.ok()) << "a bad candidate must not fail the request: "
                           << status.error_message();
  ASSERT_EQ(response.evaluations_size(), 3);
  EXPECT_EQ(response.evaluations(0).status(), v1::Evaluation::OK)
      << response.evaluations(0).message();
  EXPECT_EQ(response.evaluations(1).status(), v1::Evaluation::INVALID);
  EXPECT_THAT(response.evaluations(1).message(), HasSubstr("ms"));
  EXPECT_EQ(response.evaluations(2).status(), v1::Evaluation::OK)
      << response.evaluations(2).message();
}

TEST_F(WorkerLoopback, UnknownTopologyIsInvalidArgumentNamingTheField) {
  v1::EvaluateRequest request = QuarterCarRequest(2);
  request.mutable_model()->set_topology("tricycle");
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(status.error_message(), HasSubstr("tricycle"));
}

TEST_F(WorkerLoopback, EmptyBatchIsAnsweredWithNoEvaluations) {
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(QuarterCarRequest(0), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.evaluations_size(), 0);
}

TEST_F(WorkerLoopback, ConcurrentBatchesEachGetTheirOwnCandidatesBack) {
  // Four clients at once on a two-thread pool: batches interleave in the pool's queue, and
  // each response must still hold exactly its own candidates, in order.
  constexpr int kClients = 4;
  std::vector<v1::EvaluateRequest> requests(kClients);
  std::vector<v1::EvaluateResponse> responses(kClients);
  std::vector<grpc::Status> statuses(kClients);
  for (int c = 0; c < kClients; ++c) {
    requests[c] = QuarterCarRequest(3);
    for (v1::Candidate& candidate : *requests[c].mutable_candidates()) {
      candidate.set_id("client" + std::to_string(c) + "/" + candidate.id());
    }
  }
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] { statuses[c] = Evaluate(requests[c], &responses[c]); });
  }
  for (std::thread& t : clients) t.join();
  for (int c = 0; c < kClients; ++c) {
    ASSERT_TRUE(statuses[c].ok()) << statuses[c].error_message();
    ASSERT_EQ(responses[c].evaluations_size(), 3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(responses[c].evaluations(i).candidate_id(), requests[c].candidates(i).id());
      EXPECT_EQ(responses[c].evaluations(i).status(), v1::Evaluation::OK);
    }
  }
}

TEST_F(WorkerLoopback, HealthCheckReportsServing) {
  absl::StatusOr<std::string> overall =
      testing::CheckHealth(worker_->address(), "", absl::Seconds(10));
  ASSERT_TRUE(overall.ok()) << overall.status();
  EXPECT_EQ(*overall, "SERVING");
}

TEST_F(WorkerLoopback, SigtermExitsCleanlyWithCodeZero) {
  // One call first, so shutdown happens with the pool and the server both in use.
  v1::EvaluateResponse response;
  ASSERT_TRUE(Evaluate(QuarterCarRequest(2), &response).ok());
  // A sync client's idle channel is polled by nobody, so it would answer the server's
  // graceful GOAWAY only when gRPC's timer gives up (seconds); close it first, as a finished
  // client would.
  stub_.reset();
  ASSERT_TRUE(worker_->process().Signal(SIGTERM).ok());
  absl::StatusOr<testing::ExitStatus> exit = worker_->process().Wait(absl::Seconds(30));
  ASSERT_TRUE(exit.ok()) << exit.status();
  EXPECT_TRUE(exit->success()) << exit->ToString() << "\n" << worker_->process().StderrTail();
}

}  // namespace
}  // namespace sprung
