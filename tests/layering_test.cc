// Dependencies point one way (docs/architecture.md): no server-side library includes the CLI.
// Reads the source tree: every non-test .h and .cc under coordinator/, storage/, worker/,
// common/ and proto/, and every CMakeLists.txt there, must not name cli/ headers or link a CLI
// target (tests may use the CLI's file readers to load fixtures).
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

}  // namespace
}  // namespace sprung
