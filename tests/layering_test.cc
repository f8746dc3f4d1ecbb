// Dependencies point one way (docs/architecture.md): no server-side library includes the CLI,
// and the identification engine knows nothing of protobuf, the worker service or gRPC.
// Reads the source tree: every non-test .h and .cc under coordinator/, storage/, worker/,
// common/ and proto/, and every CMakeLists.txt there, must not name cli/ headers or link a CLI
// target (tests may use the CLI's file readers to load fixtures); the non-test sources directly
// in coordinator/identification/ must not include proto, worker/service/, gRPC or their own
// io/ and testing/ subfolders, and sprung_identification must not link those targets.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/support/binaries.h"

namespace sprung {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool IsTest(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.find("_test.") != std::string::npos || name.find("testing") != std::string::npos;
}

// The lines of `text` holding `needle`, as "file:line: text".
std::vector<std::string> Lines(const fs::path& file, const std::string& text,
                               const std::string& needle) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) {
      out.push_back(file.string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return out;
}

TEST(Layering, NoServerSideLibraryIncludesOrLinksTheCli) {
  absl::StatusOr<std::string> root = testing::SourceDir();
  ASSERT_TRUE(root.ok()) << root.status();
  std::vector<std::string> found;
  int read = 0;
  for (const char* folder : {"coordinator", "storage", "worker", "common", "proto"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(*root) / folder)) {
      if (!entry.is_regular_file()) continue;
      const fs::path& p = entry.path();
      const std::string ext = p.extension().string();
      if (p.filename() == "CMakeLists.txt") {
        ++read;
        // A test target may link the CLI's readers; the libraries may not.
        for (const std::string& line : Lines(p, Read(p), "sprung_cli")) {
          if (line.find("TEST_LIBS") == std::string::npos) found.push_back(line);
        }
      } else if ((ext == ".h" || ext == ".cc") && !IsTest(p)) {
        ++read;
        for (const std::string& line : Lines(p, Read(p), "#include \"cli/")) found.push_back(line);
      }
    }
  }
  EXPECT_GT(read, 100) << "the source tree was not found where expected";
  for (const std::string& line : found) ADD_FAILURE() << line;
}

// The engine converts nothing: coordinator/identification/io/ turns specs into problems and
// results into JSON and HTML (and links the protos), so the engine and whatever needs only it
// (the study runner's loop, the in-process CLI verbs) stay free of the wire types.
TEST(Layering, TheIdentificationEngineIncludesAndLinksNoProtoWorkerServiceOrGrpc) {
  absl::StatusOr<std::string> root = testing::SourceDir();
  ASSERT_TRUE(root.ok()) << root.status();
  const fs::path engine = fs::path(*root) / "coordinator" / "identification";
  std::vector<std::string> found;
  int read = 0;
  // Not recursive: io/ and testing/ are the engine's clients, not the engine.
  for (const auto& entry : fs::directory_iterator(engine)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& p = entry.path();
    const std::string ext = p.extension().string();
    if ((ext != ".h" && ext != ".cc") || IsTest(p)) continue;
    ++read;
    const std::string text = Read(p);
    for (const char* needle :
         {"#include \"proto/", "#include \"sprung/v1/", "#include \"google/protobuf/",
          "#include \"worker/service/", "#include \"grpcpp/",
          "#include \"coordinator/dispatch/grpc/", "#include \"coordinator/identification/io/",
          "#include \"coordinator/identification/testing/"}) {
      for (const std::string& line : Lines(p, text, needle)) found.push_back(line);
    }
  }
  // The library's own links: the LIBS of its sprung_folder_library call (its tests, after
  // TEST_LIBS, may link io/).
  const fs::path cmake = engine / "CMakeLists.txt";
  const std::string text = Read(cmake);
  const std::size_t begin = text.find("sprung_folder_library(sprung_identification ");
  ASSERT_NE(begin, std::string::npos) << cmake.string() << " defines no sprung_identification";
  std::string libs = text.substr(begin, text.find(')', begin) - begin);
  libs = libs.substr(0, libs.find("TEST_LIBS"));
  for (const char* target :
       {"sprung_proto", "sprung_worker_service", "gRPC::", "sprung_grpc_evaluator",
        "sprung_identification_io", "sprung_identification_testing"}) {
    if (libs.find(target) != std::string::npos) {
      found.push_back(cmake.string() + ": sprung_identification links " + target);
    }
  }
  EXPECT_GT(read, 20) << "the identification engine was not found where expected";
  for (const std::string& line : found) ADD_FAILURE() << line;
}

}  // namespace
}  // namespace sprung
