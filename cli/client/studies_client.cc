#include "cli/client/studies_client.h"

#include <chrono>

#include "common/security/client_credentials.h"
#include "common/status_macros.h"
#include "grpcpp/grpcpp.h"

namespace sprung::cli {
namespace {

absl::Status FromGrpc(const grpc::Status& s) {
  if (s.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(s.error_code()), s.error_message());
}

constexpr absl::Duration kUnaryDeadline = absl::Seconds(60);

// Stored identification results carry their series (tens of MiB for long records); gRPC's
// client default is 4 MiB.
constexpr int kMaxReceiveBytes = 256 << 20;

}  // namespace

StudiesClient::StudiesClient(const std::string& address) {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(kMaxReceiveBytes);
  security::ClientCredentials credentials =
      security::ClientChannelFromEnvironment(address, arguments);
  setup_ = credentials.setup;
  stub_ = v1::Studies::NewStub(credentials.channel);
}

void StudiesClient::SetDeadline(grpc::ClientContext& ctx, absl::Duration d) const {
  ctx.set_deadline(std::chrono::system_clock::now() + absl::ToChronoMilliseconds(d));
}

absl::StatusOr<v1::Study> StudiesClient::Create(const v1::StudySpec& spec) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::CreateStudyRequest req;
  *req.mutable_spec() = spec;
  v1::Study out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->CreateStudy(&ctx, req, &out)));
  return out;
}

absl::StatusOr<v1::Study> StudiesClient::Get(const std::string& id) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::GetStudyRequest req;
  req.set_id(id);
  v1::Study out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->GetStudy(&ctx, req, &out)));
  return out;
}

absl::StatusOr<v1::Decision> StudiesClient::Decide(const std::string& id,
                                                   const v1::DecisionSpec& decision) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::DecideRequest req;
  req.set_id(id);
  *req.mutable_decision() = decision;
  v1::Decision out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->Decide(&ctx, req, &out)));
  return out;
}

absl::StatusOr<v1::StudyResults> StudiesClient::Results(const std::string& id) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::GetStudyResultsRequest req;
  req.set_id(id);
  v1::StudyResults out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->GetStudyResults(&ctx, req, &out)));
  return out;
}

absl::StatusOr<std::vector<v1::Study>> StudiesClient::List() {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::ListStudiesResponse out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->ListStudies(&ctx, v1::ListStudiesRequest(), &out)));
  return std::vector<v1::Study>(out.studies().begin(), out.studies().end());
}

absl::StatusOr<v1::Study> StudiesClient::Cancel(const std::string& id) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::CancelStudyRequest req;
  req.set_id(id);
  v1::Study out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->CancelStudy(&ctx, req, &out)));
  return out;
}

absl::Status StudiesClient::Watch(const std::string& id, absl::Duration timeout,
                                  const std::function<void(const v1::ProgressEvent&)>& on_event) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, timeout);
  v1::WatchStudyRequest req;
  req.set_id(id);
  auto reader = stub_->WatchStudy(&ctx, req);
  v1::ProgressEvent e;
  while (reader->Read(&e)) on_event(e);
  return FromGrpc(reader->Finish());
}

absl::StatusOr<std::vector<v1::ProgressEvent>> StudiesClient::Watch(const std::string& id,
                                                                    absl::Duration timeout) {
  std::vector<v1::ProgressEvent> events;
  SPRUNG_RETURN_IF_ERROR(
      Watch(id, timeout, [&](const v1::ProgressEvent& e) { events.push_back(e); }));
  return events;
}

absl::StatusOr<v1::ParetoFront> StudiesClient::Front(const std::string& id, int generation) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, kUnaryDeadline);
  v1::GetParetoFrontRequest req;
  req.set_id(id);
  if (generation >= 0) req.set_generation(generation);
  v1::ParetoFront out;
  SPRUNG_RETURN_IF_ERROR(FromGrpc(stub_->GetParetoFront(&ctx, req, &out)));
  return out;
}

absl::StatusOr<std::vector<v1::StoredEvaluation>> StudiesClient::Evaluations(
    const std::string& id, int generation, const std::string& status,
    const std::function<void(int64_t read)>& on_read) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext ctx;
  SetDeadline(ctx, absl::Minutes(5));
  v1::ListEvaluationsRequest req;
  req.set_id(id);
  if (generation >= 0) req.set_generation(generation);
  req.set_status(status);
  auto reader = stub_->ListEvaluations(&ctx, req);
  std::vector<v1::StoredEvaluation> out;
  v1::StoredEvaluation e;
  while (reader->Read(&e)) {
    out.push_back(e);
    if (on_read) on_read(static_cast<int64_t>(out.size()));
  }
  SPRUNG_RETURN_IF_ERROR(FromGrpc(reader->Finish()));
  return out;
}

}  // namespace sprung::cli
