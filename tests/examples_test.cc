// Every spec under examples/ works from a clone: each is loaded as what it is (a study, an
// identification, a virtual iteration or an evaluation request), the files it names are
// resolved, and it is run through the `sprung` verb a user would run it with, against a real
// cluster (PostgreSQL, two workers, the coordinator). The long ones (kLong) are submitted and
// cancelled instead, which checks the whole spec and its files on the coordinator; their
// figures are recorded in the page each names, by the command given there.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/reliability/shared_cluster.h"
#include "yaml-cpp/yaml.h"

namespace sprung {
namespace {

namespace fs = std::filesystem;

const auto* const kCluster = ::testing::AddGlobalTestEnvironment(new testing::SharedCluster);

// Examples that take minutes on two cores, and the page that records what they give.
const std::map<std::string, std::string>& Long() {
  static const auto* long_examples = new std::map<std::string, std::string>{
      {"identify-mr-damper.yaml", "docs/identification.md"},  // 4,390 evaluations, ~10 min
      {"seed000-weighting.yaml", "docs/reproductions.md"},
      {"seed002-cab-miga.yaml", "docs/reproductions.md"},
  };
  return *long_examples;
}

enum class Kind { kStudy, kIdentification, kIteration, kRequest };

// A spec's kind from its top-level keys (the proto messages share none of these).
Kind KindOf(const YAML::Node& spec) {
  if (spec["algorithm"]) return Kind::kStudy;
  if (spec["records"]) return Kind::kIdentification;
  if (spec["record"]) return Kind::kIteration;
  return Kind::kRequest;
}

// Every `csv:` and model `definition:` file a spec names, relative to the spec's folder (as the loaders resolve them).
void CollectFiles(const YAML::Node& node, std::vector<std::string>* files) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if ((key == "csv" || key == "definition") && kv.second.IsScalar()) {
        files->push_back(kv.second.as<std::string>());
      } else {
        CollectFiles(kv.second, files);
      }
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node) CollectFiles(item, files);
  }
}

testing::CommandResult Sprung(const std::vector<std::string>& args) {
  absl::StatusOr<std::string> cli = testing::CliBinary();
  EXPECT_TRUE(cli.ok()) << cli.status();
  testing::ChildProcessOptions options;
  options.binary = cli.ok() ? *cli : "";
  options.args = args;
  options.env = {{"SPRUNG_COORDINATOR", testing::SharedCluster::Get()->coordinator()->address()}};
  options.unset_env = {"SPRUNG_WORKER"};
  absl::StatusOr<testing::CommandResult> r = testing::RunCommand(options, absl::Minutes(10));
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : testing::CommandResult{};
}

std::string StudyIdIn(const std::string& text) {
  static const std::regex kId(R"(st-[0-9a-f]{16})");
  std::smatch m;
  return std::regex_search(text, m, kId) ? m.str(0) : "";
}

void ExpectSuccess(const std::string& what, const testing::CommandResult& r) {
  EXPECT_TRUE(r.exit.success()) << what << ": " << r.exit.ToString() << "\nstderr:\n"
                                << r.stderr_text.substr(0, 3000) << "\nstdout:\n"
                                << r.stdout_text.substr(0, 1000);
}

// Submits a long study (or identification) and cancels it: the coordinator has then checked
// the whole spec, and the CLI has read every record it names.
void SubmitAndCancel(const std::string& path, Kind kind) {
  const testing::CommandResult submitted =
      kind == Kind::kStudy ? Sprung({"submit", path})
                           : Sprung({"identify", path, "--coordinator",
                                     testing::SharedCluster::Get()->coordinator()->address(),
                                     "--detach"});
  ExpectSuccess(path, submitted);
  const std::string id = StudyIdIn(submitted.stdout_text + submitted.stderr_text);
  ASSERT_FALSE(id.empty()) << path << ": no study id in\n" << submitted.stdout_text;
  ExpectSuccess(path + " (cancel)", Sprung({"cancel", id}));
}

void RunExample(const std::string& path, Kind kind) {
  switch (kind) {
    case Kind::kStudy:
      ExpectSuccess(path, Sprung({"submit", path, "--watch"}));
      break;
    case Kind::kIdentification:
      ExpectSuccess(path, Sprung({"identify", path, "--quiet", "--threads", "2"}));
      break;
    case Kind::kIteration:
      ExpectSuccess(path, Sprung({"iterate", path, "--quiet", "--threads", "2"}));
      break;
    case Kind::kRequest:
      ExpectSuccess(path, Sprung({"simulate", "--scenario", path}));
      break;
  }
}

TEST(Examples, EverySpecLoadsResolvesItsFilesAndTheShortOnesRunToTheEnd) {
  ASSERT_NE(testing::SharedCluster::Get(), nullptr);
  absl::StatusOr<std::string> source = testing::SourceDir();
  ASSERT_TRUE(source.ok()) << source.status();
  const fs::path examples = fs::path(*source) / "examples";
  std::vector<fs::path> specs;
  for (const fs::directory_entry& e : fs::directory_iterator(examples)) {
    if (e.path().extension() == ".yaml" || e.path().extension() == ".json") specs.push_back(e);
  }
  std::sort(specs.begin(), specs.end());
  ASSERT_GE(specs.size(), 5u) << examples;
  int ran = 0, submitted = 0;
  for (const fs::path& spec : specs) {
    SCOPED_TRACE(spec.filename().string());
    YAML::Node node;
    ASSERT_NO_THROW(node = YAML::LoadFile(spec.string()));
    std::vector<std::string> files;
    CollectFiles(node, &files);
    for (const std::string& f : files) {
      const fs::path resolved = spec.parent_path() / f;
      EXPECT_TRUE(fs::is_regular_file(resolved)) << f << " -> " << resolved;
      EXPECT_EQ(fs::weakly_canonical(resolved).string().rfind(fs::weakly_canonical(*source).string(), 0),
                0u)
          << f << " lies outside the repository";
    }
    const auto long_one = Long().find(spec.filename().string());
    if (long_one != Long().end()) {
      SubmitAndCancel(spec.string(), KindOf(node));
      ++submitted;
    } else {
      RunExample(spec.string(), KindOf(node));
      ++ran;
    }
  }
  std::printf("%d examples run to the end, %d long ones submitted and cancelled\n", ran, submitted);
}

TEST(Examples, EveryLongExampleExistsAndItsFiguresPageNamesIt) {
  absl::StatusOr<std::string> source = testing::SourceDir();
  ASSERT_TRUE(source.ok()) << source.status();
  for (const auto& [file, page] : Long()) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(*source) / "examples" / file)) << file;
    std::ifstream in(fs::path(*source) / page);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(file), std::string::npos) << page << " does not name examples/" << file;
  }
}

}  // namespace
}  // namespace sprung
