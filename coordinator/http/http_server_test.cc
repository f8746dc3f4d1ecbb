#include "coordinator/http/http_server.h"

#include <atomic>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "coordinator/http/view/http_fetch.h"

namespace sprung::http {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<HttpServer> EchoServer(HttpServerOptions options = {}) {
  auto server = HttpServer::Start(options, [](const HttpRequest& r) {
    std::string body = absl::StrCat(r.method, " ", r.path);
    for (const auto& [k, v] : r.query) absl::StrAppend(&body, " ", k, "=", v);
    return HttpResponse{200, "text/plain", body, {{"X-Test", "yes"}}};
  });
  EXPECT_TRUE(server.ok()) << server.status();
  return server.ok() ? *std::move(server) : nullptr;
}

std::string Address(const HttpServer& s) { return absl::StrCat("127.0.0.1:", s.port()); }

TEST(HttpServer, AnswersWithTheHandlersResponseAndDecodedPathAndQuery) {
  auto server = EchoServer();
  ASSERT_NE(server, nullptr);
  EXPECT_GT(server->port(), 0);
  auto reply = view::HttpGet(Address(*server), "/a%20b/c?x=1&name=two%2Bwords&flag");
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->status, 200);
  EXPECT_EQ(reply->body, "GET /a b/c flag= name=two+words x=1");
  EXPECT_EQ(reply->headers["x-test"], "yes");
  EXPECT_EQ(reply->headers["content-length"], std::to_string(reply->body.size()));
}

TEST(HttpServer, HeadGetsTheHeadersWithoutTheBody) {
  auto server = EchoServer();
  ASSERT_NE(server, nullptr);
  auto reply = view::HttpRequest(Address(*server), "HEAD", "/x");
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->status, 200);
  EXPECT_EQ(reply->body, "");
  EXPECT_EQ(reply->headers["content-length"], "7");  // the length of "HEAD /x"
}

TEST(HttpServer, ABadEscapeIsABadRequest) {
  auto server = EchoServer();
  ASSERT_NE(server, nullptr);
  auto reply = view::HttpGet(Address(*server), "/bad%zz");
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->status, 400);
}

TEST(HttpServer, ServesManyClientsAtOnceWithHandlersOnThePool) {
  std::atomic<int> calls{0};
  auto server = HttpServer::Start({.listen = "127.0.0.1:0", .handler_threads = 4},
                                  [&](const HttpRequest&) {
                                    ++calls;
                                    return HttpResponse{200, "text/plain", "ok", {}};
                                  });
  ASSERT_TRUE(server.ok()) << server.status();
  std::vector<std::thread> clients;
  std::atomic<int> ok{0};
  for (int i = 0; i < 16; ++i) {
    clients.emplace_back([&] {
      auto r = view::HttpGet(Address(**server), "/");
      if (r.ok() && r->status == 200 && r->body == "ok") ++ok;
    });
  }
  for (auto& c : clients) c.join();
  EXPECT_EQ(ok.load(), 16);
  EXPECT_EQ(calls.load(), 16);
}

TEST(HttpServer, RefusesABadListenAddressNamingTheField) {
  auto bad = HttpServer::Start({.listen = "nowhere"}, [](const HttpRequest&) {
    return HttpResponse{};
  });
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("http_listen"));
}

TEST(HttpServer, APortInUseIsUnavailable) {
  auto first = EchoServer();
  ASSERT_NE(first, nullptr);
  auto second = HttpServer::Start({.listen = Address(*first)}, [](const HttpRequest&) {
    return HttpResponse{};
  });
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), absl::StatusCode::kUnavailable);
}

TEST(HttpServer, StopClosesThePort) {
  auto server = EchoServer();
  ASSERT_NE(server, nullptr);
  const std::string address = Address(*server);
  server->Stop();
  EXPECT_FALSE(view::HttpGet(address, "/", absl::Seconds(2)).ok());
}

}  // namespace
}  // namespace sprung::http
