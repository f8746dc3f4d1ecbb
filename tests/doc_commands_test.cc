// Every command the user is shown runs as printed: the `sh` block of README's "Using it" and
// every `sh` block and `$ ` line of docs/cli.md, run by bash in a scratch directory that looks
// like the repository (its entries linked, `build` the tree under test), against a real
// cluster (PostgreSQL, two workers, the coordinator). Where a page shows what a `$ ` command
// prints, those lines must appear in its output, in order (timings in parentheses aside).
//
// The pages write three placeholders, filled in here as a user would fill them in:
//   HOST:PORT         the coordinator's address (also $SPRUNG_COORDINATOR, as scripts/demo
//                     prints it)
//   WORKER_HOST:PORT  a worker's address
//   ST_ID             the id of the study the last command before it submitted
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/strip.h"
#include "gtest/gtest.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/doc_commands.h"
#include "tests/support/reliability/shared_cluster.h"

namespace sprung {
namespace {

namespace fs = std::filesystem;
using testing::DocCommand;

const auto* const kCluster = ::testing::AddGlobalTestEnvironment(new testing::SharedCluster);

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A directory whose entries are links to the source tree's, and `build` to the build tree,
// so commands read the repository's files and write their outputs (fit.html, road.csv)
// somewhere that is thrown away.
fs::path ScratchRepository(const std::string& source, const std::string& build) {
  const fs::path dir = fs::temp_directory_path() /
                       absl::StrCat("sprung-doc-commands-", ::getpid(), "-",
                                    ::testing::UnitTest::GetInstance()->random_seed());
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(source)) {
    const std::string name = e.path().filename().string();
    if (name == "build" || name == ".git" || name == ".sprung") continue;
    fs::create_symlink(e.path(), dir / name);
  }
  fs::create_symlink(build, dir / "build");
  return dir;
}

// The last study id a command printed: `submitted ID (...)` (submit), `study ID` (identify
// --coordinator, on stderr), a line that is only the id (--detach) or a study as JSON.
std::string SubmittedId(const testing::CommandResult& r, const std::string& previous) {
  static const std::regex kId(
      R"re((?:^|\n)(?:submitted |study )?(st-[0-9a-f]{16})(?= \(|\n|$)|"id":"(st-[0-9a-f]{16})")re");
  std::string id = previous;
  for (const std::string* text : {&r.stderr_text, &r.stdout_text}) {
    for (auto it = std::sregex_iterator(text->begin(), text->end(), kId);
         it != std::sregex_iterator(); ++it) {
      id = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
    }
  }
  return id;
}

// Timings change from run to run: "(0.025 s)" is compared as "(T s)".
std::string MaskTimings(const std::string& line) {
  static const std::regex kTiming(R"(\([0-9.]+ s\))");
  return std::regex_replace(line, kTiming, "(T s)");
}

void RunPage(const std::string& page, const std::vector<DocCommand>& commands) {
  testing::StudyCluster* cluster = testing::SharedCluster::Get();
  ASSERT_NE(cluster, nullptr);
  absl::StatusOr<std::string> source = testing::SourceDir();
  absl::StatusOr<std::string> build = testing::BuildDir();
  ASSERT_TRUE(source.ok() && build.ok());
  ASSERT_FALSE(commands.empty()) << page << ": no commands found";
  const fs::path scratch = ScratchRepository(*source, *build);
  const std::string coordinator = cluster->coordinator()->address();
  const std::string worker = cluster->worker_address(0);
  std::string study_id;
  for (const DocCommand& command : commands) {
    std::string text = absl::StrReplaceAll(
        command.text, {{"WORKER_HOST:PORT", worker}, {"HOST:PORT", coordinator}});
    if (text.find("ST_ID") != std::string::npos) {
      ASSERT_FALSE(study_id.empty())
          << page << ":" << command.line << ": ST_ID before any command submitted a study";
      text = absl::StrReplaceAll(text, {{"ST_ID", study_id}});
    }
    testing::ChildProcessOptions options;
    options.binary = "/bin/bash";
    options.args = {"-c", absl::StrCat("set -o pipefail; cd '", scratch.string(), "' && ", text)};
    options.env = {{"PATH", absl::StrCat(*build, "/cli:", *build, "/worker:", *build,
                                         "/coordinator:/usr/bin:/bin")},
                   {"SPRUNG_COORDINATOR", coordinator}};
    options.unset_env = {"SPRUNG_WORKER"};
    options.name = "doc-command";
    absl::StatusOr<testing::CommandResult> r = testing::RunCommand(options, absl::Minutes(10));
    ASSERT_TRUE(r.ok()) << page << ":" << command.line << ": " << text << "\n" << r.status();
    EXPECT_TRUE(r->exit.success())
        << page << ":" << command.line << ": " << text << "\n"
        << r->exit.ToString() << "\nstderr:\n" << r->stderr_text.substr(0, 3000)
        << "\nstdout:\n" << r->stdout_text.substr(0, 1000);
    study_id = SubmittedId(*r, study_id);
    if (command.expected_output.empty()) continue;
    std::vector<std::string> actual;
    std::istringstream lines(r->stdout_text);
    for (std::string l; std::getline(lines, l);) actual.push_back(MaskTimings(l));
    std::size_t at = 0;
    for (const std::string& want : command.expected_output) {
      const std::string masked = MaskTimings(want);
      while (at < actual.size() && actual[at] != masked) ++at;
      EXPECT_LT(at, actual.size())
          << page << ":" << command.line << ": `" << text << "` does not print, in order:\n"
          << masked << "\nit printed:\n" << absl::StrJoin(actual, "\n");
      if (at == actual.size()) break;
      ++at;
    }
  }
  fs::remove_all(scratch);
}

std::vector<DocCommand> CommandsOf(const std::string& relative, const std::string& section) {
  absl::StatusOr<std::string> source = testing::SourceDir();
  EXPECT_TRUE(source.ok());
  const std::string text = ReadFile(fs::path(*source) / relative);
  EXPECT_FALSE(text.empty()) << relative;
  return testing::DocCommands(text, section);
}

TEST(DocCommands, ThePageReaderJoinsContinuationsSkipsCommentsAndKeepsShownOutput) {
  const std::string page =
      "# Top\n```sh\nsprung a \\\n    --b  # note\n# only a comment\n\nsprung c\n```\n"
      "## Using it\n```\n$ sprung d\nline 1\n$ sprung e\n```\n```yaml\nkey: v\n```\n"
      "## Next\n```sh\nsprung f\n```\n";
  const std::vector<DocCommand> all = testing::DocCommands(page, "");
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0].text, "sprung a --b  # note");
  EXPECT_EQ(all[0].line, 3);
  EXPECT_EQ(all[1].text, "sprung c");
  EXPECT_EQ(all[2].text, "sprung d");
  EXPECT_EQ(all[2].expected_output, std::vector<std::string>{"line 1"});
  EXPECT_TRUE(all[3].expected_output.empty());
  EXPECT_EQ(all[4].text, "sprung f");
  const std::vector<DocCommand> section = testing::DocCommands(page, "Using it");
  ASSERT_EQ(section.size(), 2u);
  EXPECT_EQ(section[0].text, "sprung d");
  EXPECT_EQ(section[1].text, "sprung e");
}

TEST(DocCommands, EveryCommandOfReadmesUsingItRunsAsPrinted) {
  RunPage("README.md", CommandsOf("README.md", "Using it"));
}

TEST(DocCommands, EveryCommandOfTheCliPageRunsAsPrintedAndPrintsWhatItShows) {
  RunPage("docs/cli.md", CommandsOf("docs/cli.md", ""));
}

}  // namespace
}  // namespace sprung
