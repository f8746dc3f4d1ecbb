#include "worker/service/grpc_status.h"

#include "gtest/gtest.h"

namespace sprung::worker {
namespace {

TEST(GrpcStatus, OkMapsToOk) {
  EXPECT_TRUE(ToGrpcStatus(absl::OkStatus()).ok());
  EXPECT_TRUE(FromGrpcStatus(grpc::Status::OK).ok());
}

TEST(GrpcStatus, CodeAndMessagePassUnchangedBothWays) {
  const grpc::Status status =
      ToGrpcStatus(absl::InvalidArgumentError("model.topology: unknown topology 'tricycle'"));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status.error_message(), "model.topology: unknown topology 'tricycle'");
  const absl::Status back = FromGrpcStatus(status);
  EXPECT_EQ(back.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(back.message(), "model.topology: unknown topology 'tricycle'");
  EXPECT_EQ(FromGrpcStatus(grpc::Status(grpc::StatusCode::UNAVAILABLE, "gone")).code(),
            absl::StatusCode::kUnavailable);
  EXPECT_EQ(ToGrpcStatus(absl::DeadlineExceededError("late")).error_code(),
            grpc::StatusCode::DEADLINE_EXCEEDED);
}

TEST(GrpcStatus, CodeOutsideTheCanonicalRangeBecomesUnknown) {
  const absl::Status odd(static_cast<absl::StatusCode>(42), "from the future");
  EXPECT_EQ(ToGrpcStatus(odd).error_code(), grpc::StatusCode::UNKNOWN);
}

}  // namespace
}  // namespace sprung::worker
