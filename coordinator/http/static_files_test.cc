#include "coordinator/http/static_files.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gtest/gtest.h"

namespace sprung::http {
namespace {

namespace fs = std::filesystem;

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::path(::testing::TempDir()) / ("static-" + std::to_string(::getpid()));
    fs::create_directories(base_ / "root" / "vendor");
    Write(base_ / "root" / "index.html", "<p>index</p>");
    Write(base_ / "root" / "vendor" / "lib.js", "var x;");
    Write(base_ / "secret.txt", "outside");
    fs::create_symlink(base_ / "secret.txt", base_ / "root" / "link.txt");
  }
  void TearDown() override { fs::remove_all(base_); }
  static void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  std::string root() const { return (base_ / "root").string(); }
  fs::path base_;
};

TEST_F(StaticFilesTest, RootIsIndexAndFilesCarryTheirContentType) {
  HttpResponse index = ServeStaticFile(root(), "/");
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.body, "<p>index</p>");
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  HttpResponse js = ServeStaticFile(root(), "/vendor/lib.js");
  EXPECT_EQ(js.status, 200);
  EXPECT_EQ(js.content_type, "text/javascript; charset=utf-8");
}

TEST_F(StaticFilesTest, NothingOutsideTheRootIsServed) {
  EXPECT_EQ(ServeStaticFile(root(), "/../secret.txt").status, 404);
  EXPECT_EQ(ServeStaticFile(root(), "/vendor/../../secret.txt").status, 404);
  EXPECT_EQ(ServeStaticFile(root(), "/link.txt").status, 404);  // a symlink leaving the root
  EXPECT_EQ(ServeStaticFile(root(), "/missing.js").status, 404);
  EXPECT_EQ(ServeStaticFile(root(), "/vendor").status, 404);  // a directory
  EXPECT_EQ(ServeStaticFile("", "/").status, 404);
}

}  // namespace
}  // namespace sprung::http
