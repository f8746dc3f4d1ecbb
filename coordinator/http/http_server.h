// HttpServer: a small HTTP/1.1 server on Boost.Beast for the coordinator's operational
// endpoints and dashboard (coordinator/http/dashboard_routes.h). One I/O thread accepts and
// parses; handlers run on a separate pool because they may block (database reads), and
// their responses are written back on the I/O thread. Keep-alive is honoured; idle or slow
// connections are closed after `idle_timeout`; beyond `max_connections` new connections get
// 503 at once, so a flood cannot exhaust threads or memory.
//
//   auto server = HttpServer::Start({.listen = "127.0.0.1:0"}, [](const HttpRequest& r) {
//     return HttpResponse{200, "text/plain", "ok\n"};
//   });
//   int port = (*server)->port();
//
// Thread-safe; the handler is called concurrently from the pool's threads.
#ifndef SPRUNG_COORDINATOR_HTTP_HTTP_SERVER_H_
#define SPRUNG_COORDINATOR_HTTP_HTTP_SERVER_H_

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace sprung::http {

struct HttpRequest {
  std::string method;                        // "GET", "HEAD", ...
  std::string path;                          // decoded, without the query
  std::map<std::string, std::string> query;  // decoded; the last value of a repeated key
  std::string authorization;                 // the Authorization header, if any
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::map<std::string, std::string> headers;  // extra headers (Cache-Control, Allow, ...)
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

struct HttpServerOptions {
  std::string listen = "127.0.0.1:0";  // HOST:PORT; port 0 picks a free one
  int handler_threads = 4;             // concurrent handler calls
  int max_connections = 64;
  std::chrono::seconds idle_timeout{30};
  size_t max_request_bytes = 64 * 1024;  // requests carry no body we need

  absl::Status Validate() const;  // INVALID_ARGUMENT naming the field
};

// "host:port" -> (host, port). INVALID_ARGUMENT naming `field` when malformed.
absl::StatusOr<std::pair<std::string, int>> SplitHostPort(const std::string& text,
                                                          const std::string& field);

class HttpServer {
 public:
  // Binds and starts serving. INVALID_ARGUMENT for bad options, UNAVAILABLE when the address
  // cannot be bound.
  static absl::StatusOr<std::unique_ptr<HttpServer>> Start(const HttpServerOptions& options,
                                                           HttpHandler handler);
  ~HttpServer();  // Stop()

  int port() const;
  const std::string& host() const;
  // Stops accepting, closes connections and waits for running handlers. Idempotent.
  void Stop();

  class Impl;

 private:
  explicit HttpServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Percent-decoding of a URL component ('+' stays '+'); nullopt-like false on a bad escape.
bool UrlDecode(const std::string& in, std::string* out);

}  // namespace sprung::http

#endif  // SPRUNG_COORDINATOR_HTTP_HTTP_SERVER_H_
