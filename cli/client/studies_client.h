// A synchronous client of sprung.v1.Studies for the CLI and multi-process tests: every call has a
// deadline and returns absl::Status with the server's code and message. Not thread-safe.
#ifndef SPRUNG_CLI_CLIENT_STUDIES_CLIENT_H_
#define SPRUNG_CLI_CLIENT_STUDIES_CLIENT_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "sprung/v1/studies.grpc.pb.h"

namespace sprung::cli {

class StudiesClient {
 public:
  // Credentials come from the environment (common/security): SPRUNG_TLS_CA (and
  // SPRUNG_TLS_CERT / SPRUNG_TLS_KEY / SPRUNG_TLS_SERVER_NAME) for TLS, SPRUNG_TOKEN_FILE or
  // SPRUNG_TOKEN for the bearer token. A bad setting fails every call with its message.
  explicit StudiesClient(const std::string& address);

  absl::StatusOr<v1::Study> Create(const v1::StudySpec& spec);
  absl::StatusOr<v1::Study> Get(const std::string& id);
  absl::StatusOr<std::vector<v1::Study>> List();
  absl::StatusOr<v1::Study> Cancel(const std::string& id);
  // Every event of WatchStudy until the stream ends (or `timeout`).
  absl::StatusOr<std::vector<v1::ProgressEvent>> Watch(const std::string& id,
                                                       absl::Duration timeout);
  // The same, handing each event to `on_event` as it arrives.
  absl::Status Watch(const std::string& id, absl::Duration timeout,
                     const std::function<void(const v1::ProgressEvent&)>& on_event);
  absl::StatusOr<v1::ParetoFront> Front(const std::string& id, int generation = -1);
  // generation < 0: every generation; empty status: every status.
  // Runs a decision (TOPSIS) on the study and stores it (sprung decide).
  absl::StatusOr<v1::Decision> Decide(const std::string& id, const v1::DecisionSpec& decision);
  // The study's stored analyses and decisions.
  absl::StatusOr<v1::StudyResults> Results(const std::string& id);
  // `on_read` (may be empty) is told the number of rows read so far after each one.
  absl::StatusOr<std::vector<v1::StoredEvaluation>> Evaluations(
      const std::string& id, int generation = -1, const std::string& status = "",
      const std::function<void(int64_t read)>& on_read = {});

 private:
  // Every call's deadline.
  void SetDeadline(grpc::ClientContext& ctx, absl::Duration d) const;
  // The setup error (unreadable CA or token file), checked by every call.
  absl::Status setup_;
  std::unique_ptr<v1::Studies::Stub> stub_;
};

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_CLIENT_STUDIES_CLIENT_H_
