#include "coordinator/http/http_server.h"

#include <atomic>
#include <optional>
#include <thread>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "boost/asio/ip/tcp.hpp"
#include "boost/asio/post.hpp"
#include "boost/asio/thread_pool.hpp"
#include "boost/beast/core.hpp"
#include "boost/beast/http.hpp"
#include "common/status_macros.h"

namespace sprung::http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;

absl::Status HttpServerOptions::Validate() const {
  SPRUNG_RETURN_IF_ERROR(SplitHostPort(listen, "http_listen").status());
  if (handler_threads < 1) return absl::InvalidArgumentError("handler_threads: must be >= 1");
  if (max_connections < 1) return absl::InvalidArgumentError("max_connections: must be >= 1");
  if (idle_timeout.count() <= 0) return absl::InvalidArgumentError("idle_timeout: must be > 0");
  return absl::OkStatus();
}

absl::StatusOr<std::pair<std::string, int>> SplitHostPort(const std::string& text,
                                                          const std::string& field) {
  const size_t colon = text.rfind(':');
  int port = -1;
  if (colon == std::string::npos || colon == 0 ||
      !absl::SimpleAtoi(text.substr(colon + 1), &port) || port < 0 || port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": '", text, "' is not HOST:PORT with a port in 0..65535"));
  }
  std::string host = text.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);  // [::1]:8080
  }
  return std::make_pair(host, port);
}

bool UrlDecode(const std::string& in, std::string* out) {
  out->clear();
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out->push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    int value = 0;
    for (int k = 1; k <= 2; ++k) {
      const char c = in[i + k];
      value <<= 4;
      if (c >= '0' && c <= '9') {
        value |= c - '0';
      } else if (c >= 'a' && c <= 'f') {
        value |= c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        value |= c - 'A' + 10;
      } else {
        return false;
      }
    }
    out->push_back(static_cast<char>(value));
    i += 2;
  }
  return true;
}

namespace {

// Target "/a/b?x=1&y=2" -> path and query; false when an escape is malformed.
bool ParseTarget(const std::string& target, HttpRequest* request) {
  const size_t q = target.find('?');
  if (!UrlDecode(target.substr(0, q), &request->path)) return false;
  if (q == std::string::npos) return true;
  for (absl::string_view pair : absl::StrSplit(target.substr(q + 1), '&', absl::SkipEmpty())) {
    std::vector<std::string> kv = absl::StrSplit(pair, absl::MaxSplits('=', 1));
    std::string key, value;
    if (!UrlDecode(kv[0], &key) || !UrlDecode(kv.size() > 1 ? kv[1] : "", &value)) return false;
    request->query[key] = value;
  }
  return true;
}

}  // namespace

class HttpServer::Impl {
 public:
  Impl(HttpServerOptions options, HttpHandler handler)
      : options_(std::move(options)),
        handler_(std::move(handler)),
        pool_(static_cast<size_t>(options_.handler_threads)),
        acceptor_(ioc_) {}

  absl::Status Bind() {
    SPRUNG_ASSIGN_OR_RETURN(auto hp, SplitHostPort(options_.listen, "http_listen"));
    host_ = hp.first;
    beast::error_code ec;
    const auto address = asio::ip::make_address(host_ == "localhost" ? "127.0.0.1" : host_, ec);
    if (ec) {
      return absl::InvalidArgumentError(
          absl::StrCat("http_listen: '", host_, "' is not an IP address"));
    }
    const tcp::endpoint endpoint(address, static_cast<unsigned short>(hp.second));
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      return absl::UnavailableError(
          absl::StrCat("http_listen: cannot listen on ", options_.listen, ": ", ec.message()));
    }
    port_ = acceptor_.local_endpoint().port();
    Accept();
    io_thread_ = std::thread([this] { ioc_.run(); });
    return absl::OkStatus();
  }

  void Stop() {
    if (stopped_.exchange(true)) return;
    asio::post(ioc_, [this] {
      beast::error_code ec;
      acceptor_.close(ec);
    });
    pool_.join();  // running handlers finish; their writes are dropped with the io context
    ioc_.stop();
    if (io_thread_.joinable()) io_thread_.join();
  }

  int port() const { return port_; }
  const std::string& host() const { return host_; }

 private:
  class Session;

  void Accept();

  // Sessions may outlive Stop() inside the io context and the pool, and they touch
  // options_ and connections_ when destroyed: those are declared (so destroyed) first.
  HttpServerOptions options_;
  HttpHandler handler_;
  std::atomic<int> connections_{0};
  std::atomic<bool> stopped_{false};
  std::string host_;
  int port_ = 0;
  asio::io_context ioc_{1};
  asio::thread_pool pool_;
  tcp::acceptor acceptor_;
  std::thread io_thread_;
};

class HttpServer::Impl::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(Impl* server, tcp::socket socket) : server_(server), stream_(std::move(socket)) {}
  ~Session() { --server_->connections_; }

  void Read() {
    parser_.emplace();
    parser_->header_limit(static_cast<uint32_t>(server_->options_.max_request_bytes));
    parser_->body_limit(server_->options_.max_request_bytes);
    stream_.expires_after(server_->options_.idle_timeout);
    bhttp::async_read(stream_, buffer_, *parser_,
                      [self = shared_from_this()](beast::error_code ec, size_t) {
                        self->OnRead(ec);
                      });
  }

  void RefuseBusy() {
    HttpResponse busy{503, "text/plain; charset=utf-8", "too many connections\n", {}};
    Write(busy, 11, false, false);
  }

 private:
  void OnRead(beast::error_code ec) {
    if (ec) {  // closed, timed out, or a malformed request
      if (ec != bhttp::error::end_of_stream && ec != beast::error::timeout &&
          ec != asio::error::operation_aborted && ec != asio::error::connection_reset) {
        Write(HttpResponse{400, "text/plain; charset=utf-8", "bad request\n", {}}, 11, false,
              false);
        return;
      }
      Close();
      return;
    }
    auto request = parser_->release();
    HttpRequest r;
    r.method = std::string(request.method_string());
    r.authorization = std::string(request[bhttp::field::authorization]);
    const bool keep_alive = request.keep_alive();
    const unsigned version = request.version();
    const bool head = request.method() == bhttp::verb::head;
    if (!ParseTarget(std::string(request.target()), &r)) {
      Write(HttpResponse{400, "text/plain; charset=utf-8", "bad URL escape\n", {}}, version,
            keep_alive, false);
      return;
    }
    stream_.expires_never();
    asio::post(server_->pool_, [self = shared_from_this(), r = std::move(r), version,
                                keep_alive, head]() {
      HttpResponse response = self->server_->handler_(r);
      asio::post(self->stream_.get_executor(),
                 [self, response = std::move(response), version, keep_alive, head]() {
                   self->Write(response, version, keep_alive, head);
                 });
    });
  }

  void Write(const HttpResponse& response, unsigned version, bool keep_alive, bool head) {
    auto res = std::make_shared<bhttp::response<bhttp::string_body>>();
    res->version(version);
    res->result(static_cast<bhttp::status>(response.status));
    res->set(bhttp::field::server, "sprung-coordinator");
    res->set(bhttp::field::content_type, response.content_type);
    for (const auto& [k, v] : response.headers) res->set(k, v);
    res->keep_alive(keep_alive);
    res->body() = response.body;
    res->prepare_payload();
    if (head) res->body().clear();  // Content-Length stays that of the GET
    stream_.expires_after(server_->options_.idle_timeout);
    bhttp::async_write(stream_, *res,
                       [self = shared_from_this(), res, keep_alive](beast::error_code ec, size_t) {
                         if (ec || !keep_alive) {
                           self->Close();
                         } else {
                           self->Read();
                         }
                       });
  }

  void Close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  Impl* server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<bhttp::request_parser<bhttp::empty_body>> parser_;
};

void HttpServer::Impl::Accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // closed by Stop()
    auto session = std::make_shared<Session>(this, std::move(socket));
    if (connections_.fetch_add(1) >= options_.max_connections) {
      session->RefuseBusy();
    } else {
      session->Read();
    }
    Accept();
  });
}

absl::StatusOr<std::unique_ptr<HttpServer>> HttpServer::Start(const HttpServerOptions& options,
                                                              HttpHandler handler) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  auto impl = std::make_unique<Impl>(options, std::move(handler));
  if (absl::Status s = impl->Bind(); !s.ok()) return s;
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HttpServer::~HttpServer() { Stop(); }
int HttpServer::port() const { return impl_->port(); }
const std::string& HttpServer::host() const { return impl_->host(); }
void HttpServer::Stop() { impl_->Stop(); }

}  // namespace sprung::http
