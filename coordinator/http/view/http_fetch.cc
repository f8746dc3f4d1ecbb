#include "coordinator/http/view/http_fetch.h"

#include <cctype>
#include <chrono>

#include "absl/strings/str_cat.h"
#include "boost/asio/connect.hpp"
#include "boost/asio/ip/tcp.hpp"
#include "boost/beast/core.hpp"
#include "boost/beast/http.hpp"

namespace sprung::view {

namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = boost::asio::ip::tcp;

absl::StatusOr<HttpReply> HttpRequest(const std::string& address, const std::string& method,
                                      const std::string& target, absl::Duration timeout,
                                      const std::string& bearer_token) {
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrCat("address: '", address, "' is not HOST:PORT"));
  }
  boost::asio::io_context ioc;
  tcp::resolver resolver(ioc);
  beast::tcp_stream stream(ioc);
  beast::error_code ec;
  const auto endpoints = resolver.resolve(address.substr(0, colon), address.substr(colon + 1), ec);
  if (ec) return absl::UnavailableError(absl::StrCat("resolve ", address, ": ", ec.message()));
  HttpReply reply;
  bool done = false;
  bhttp::request<bhttp::empty_body> req{bhttp::string_to_verb(method), target, 11};
  req.set(bhttp::field::host, address);
  req.set(bhttp::field::connection, "close");
  if (!bearer_token.empty()) req.set(bhttp::field::authorization, "Bearer " + bearer_token);
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(256 * 1024 * 1024);
  if (req.method() == bhttp::verb::head) parser.skip(true);  // headers only, by definition
  beast::flat_buffer buffer;
  stream.expires_after(absl::ToChronoMilliseconds(timeout));
  stream.async_connect(endpoints, [&](beast::error_code e, const tcp::endpoint&) {
    if (e) {
      ec = e;
      return;
    }
    bhttp::async_write(stream, req, [&](beast::error_code e2, size_t) {
      if (e2) {
        ec = e2;
        return;
      }
      bhttp::async_read(stream, buffer, parser, [&](beast::error_code e3, size_t) {
        ec = e3;
        done = !e3;
      });
    });
  });
  ioc.run();
  if (!done) {
    if (ec == beast::error::timeout) {
      return absl::DeadlineExceededError(absl::StrCat("GET ", address, target, ": timed out"));
    }
    return absl::UnavailableError(absl::StrCat(method, " ", address, target, ": ", ec.message()));
  }
  const auto& res = parser.get();
  reply.status = static_cast<int>(res.result_int());
  reply.body = res.body();
  for (const auto& field : res) {
    std::string name(field.name_string());
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    reply.headers[name] = std::string(field.value());
  }
  reply.content_type = reply.headers["content-type"];
  return reply;
}

}  // namespace sprung::view
