// A minimal HTTP/1.1 client for the coordinator's HTTP port (`sprung report --http`, tests):
// one request on a fresh connection, with a deadline. Thread-safe (no shared state).
#ifndef SPRUNG_COORDINATOR_HTTP_VIEW_HTTP_FETCH_H_
#define SPRUNG_COORDINATOR_HTTP_VIEW_HTTP_FETCH_H_

#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace sprung::view {

struct HttpReply {
  int status = 0;
  std::string content_type;
  std::string body;
  std::map<std::string, std::string> headers;  // lower-case names
};

// `address` is "HOST:PORT"; `target` the path and query ("/metrics"); `bearer_token`, when not
// empty, goes in an Authorization header. UNAVAILABLE when the connection fails,
// DEADLINE_EXCEEDED after `timeout`.
absl::StatusOr<HttpReply> HttpRequest(const std::string& address, const std::string& method,
                                      const std::string& target,
                                      absl::Duration timeout = absl::Seconds(10),
                                      const std::string& bearer_token = "");
inline absl::StatusOr<HttpReply> HttpGet(const std::string& address, const std::string& target,
                                         absl::Duration timeout = absl::Seconds(10),
                                         const std::string& bearer_token = "") {
  return HttpRequest(address, "GET", target, timeout, bearer_token);
}

}  // namespace sprung::view

#endif  // SPRUNG_COORDINATOR_HTTP_VIEW_HTTP_FETCH_H_
