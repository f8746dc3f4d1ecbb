#include "cli/worker_client.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "common/security/client_credentials.h"
#include "common/status_macros.h"
#include "grpcpp/grpcpp.h"
#include "worker/service/grpc_status.h"

namespace sprung::cli {
namespace {

absl::Status Annotate(const grpc::Status& status, const std::string& target) {
  absl::Status s = worker::FromGrpcStatus(status);
  return absl::Status(s.code(), absl::StrCat("worker ", target, ": ", s.message()));
}

}  // namespace

WorkerClient::WorkerClient(const std::string& target, int max_message_mb) : target_(target) {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(max_message_mb * 1024 * 1024);
  arguments.SetMaxSendMessageSize(max_message_mb * 1024 * 1024);
  security::ClientCredentials credentials =
      security::ClientChannelFromEnvironment(target, arguments);
  setup_ = credentials.setup;
  stub_ = v1::Simulator::NewStub(credentials.channel);
}

void WorkerClient::SetDeadline(grpc::ClientContext* context, absl::Duration deadline) const {
  context->set_deadline(std::chrono::system_clock::now() + absl::ToChronoMilliseconds(deadline));
}

absl::StatusOr<v1::ListModelsResponse> WorkerClient::ListModels(absl::Duration deadline) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext context;
  SetDeadline(&context, deadline);
  v1::ListModelsResponse response;
  grpc::Status status = stub_->ListModels(&context, v1::ListModelsRequest(), &response);
  if (!status.ok()) return Annotate(status, target_);
  return response;
}

absl::StatusOr<v1::EvaluateResponse> WorkerClient::Evaluate(const v1::EvaluateRequest& request,
                                                            absl::Duration deadline) {
  SPRUNG_RETURN_IF_ERROR(setup_);
  grpc::ClientContext context;
  SetDeadline(&context, deadline);
  v1::EvaluateResponse response;
  grpc::Status status = stub_->Evaluate(&context, request, &response);
  if (!status.ok()) return Annotate(status, target_);
  return response;
}

}  // namespace sprung::cli
