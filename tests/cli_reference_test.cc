// The `sprung` binary against its reference: every verb's --help is the ```help block of its
// section in docs/cli.md, byte for byte, so the page cannot drift from the code; and the bash
// completion script generated from the same definitions completes verbs, nested verbs, flags
// and file names. After changing a verb's flags, regenerate the blocks with
//   SPRUNG_UPDATE_CLI_DOCS=1 build/tests/sprung_cli_reference_test
// and write the prose around them.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAreArray;

constexpr char kFence[] = "```";
constexpr char kHelpFence[] = "```help";

std::string DocsPath() { return testing::SourceDir().value() + "/docs/cli.md"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The help text as the page holds it: no trailing blank lines.
std::string Trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// CLI11 lists an option's "Excludes:" and "Needs:" in the order of the options' addresses,
// which differs from run to run: the page and the comparison use them sorted.
std::string SortedRelations(const std::string& help) {
  std::vector<std::string> lines = absl::StrSplit(help, '\n');
  for (std::string& line : lines) {
    for (const char* relation : {" Excludes: ", " Needs: "}) {
      const std::size_t at = line.find(relation);
      if (at == std::string::npos) continue;
      const std::size_t from = at + std::string(relation).size();
      std::vector<std::string> names = absl::StrSplit(line.substr(from), ' ', absl::SkipEmpty());
      std::sort(names.begin(), names.end());
      line = absl::StrCat(line.substr(0, from), absl::StrJoin(names, " "));
    }
  }
  return absl::StrJoin(lines, "\n");
}

std::string Help(const std::vector<std::string>& verb) {
  std::vector<std::string> args = verb;
  args.push_back("--help");
  absl::StatusOr<testing::CommandResult> r = testing::RunSprung(args, absl::Minutes(1));
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok()) return "";
  EXPECT_EQ(r->exit.code, 0) << absl::StrJoin(verb, " ") << ": " << r->stderr_text;
  return SortedRelations(Trimmed(r->stdout_text));
}

// The names listed under "Subcommands:" of a help text.
std::vector<std::string> Subcommands(const std::string& help) {
  std::vector<std::string> names;
  bool in = false;
  for (absl::string_view line : absl::StrSplit(help, '\n')) {
    if (line == "Subcommands:") {
      in = true;
    } else if (in && absl::StartsWith(line, "  ")) {
      names.push_back(std::string(absl::StripLeadingAsciiWhitespace(line).substr(
          0, absl::StripLeadingAsciiWhitespace(line).find(' '))));
    } else if (in && !line.empty()) {
      in = false;
    }
  }
  return names;
}

// Every verb the binary has, nested ones as {"doe", "design"}, with its help text.
std::map<std::vector<std::string>, std::string> AllHelp() {
  std::map<std::vector<std::string>, std::string> all;
  std::vector<std::vector<std::string>> todo;
  for (const std::string& v : Subcommands(Help({}))) todo.push_back({v});
  while (!todo.empty()) {
    std::vector<std::string> verb = todo.back();
    todo.pop_back();
    const std::string help = Help(verb);
    all[verb] = help;
    for (const std::string& sub : Subcommands(help)) {
      std::vector<std::string> nested = verb;
      nested.push_back(sub);
      todo.push_back(nested);
    }
  }
  return all;
}

// The ```help blocks of the page, each under a heading "### sprung VERB" that names its verb
// ("### sprung doe design" -> {"doe", "design"}); `text` is empty for an empty block, whose
// help SPRUNG_UPDATE_CLI_DOCS then fills in.
struct HelpBlock {
  std::string text;
  std::size_t begin = 0;  // offset of the text in the page
  std::size_t end = 0;    // one past it (begin for an empty block)
};

std::vector<std::string> HeadingVerb(const std::string& page, std::size_t before) {
  const std::size_t heading = page.rfind("\n### sprung ", before);
  if (heading == std::string::npos) return {};
  const std::size_t from = heading + std::string("\n### sprung ").size();
  return absl::StrSplit(page.substr(from, page.find('\n', from) - from), ' ', absl::SkipEmpty());
}

std::map<std::vector<std::string>, HelpBlock> HelpBlocks(const std::string& page) {
  std::map<std::vector<std::string>, HelpBlock> blocks;
  std::size_t at = 0;
  while ((at = page.find(absl::StrCat("\n", kHelpFence, "\n"), at)) != std::string::npos) {
    HelpBlock b;
    b.begin = at + 2 + std::string(kHelpFence).size();
    if (page.compare(b.begin, std::string(kFence).size(), kFence) == 0) {
      b.end = b.begin;  // an empty block
    } else {
      b.end = page.find(absl::StrCat("\n", kFence), b.begin);
      if (b.end == std::string::npos) break;
      b.text = page.substr(b.begin, b.end - b.begin);
    }
    const std::vector<std::string> verb = HeadingVerb(page, at);
    EXPECT_FALSE(verb.empty()) << "a help block under no '### sprung VERB' heading:\n" << b.text;
    if (!b.text.empty()) {
      EXPECT_THAT(b.text, HasSubstr(absl::StrCat("Usage: sprung ", absl::StrJoin(verb, " "))))
          << "the help block under '### sprung " << absl::StrJoin(verb, " ")
          << "' is another verb's";
    }
    EXPECT_EQ(blocks.count(verb), 0u) << absl::StrJoin(verb, " ") << ": two help blocks";
    blocks[verb] = b;
    at = b.end;
  }
  return blocks;
}

TEST(CliReference, EveryVerbsHelpIsItsBlockInDocsCliMd) {
  const std::map<std::vector<std::string>, std::string> help = AllHelp();
  ASSERT_GE(help.size(), 20u);  // 21 verbs, doe's two and completion
  std::string page = ReadFile(DocsPath());
  ASSERT_FALSE(page.empty()) << DocsPath();
  const std::map<std::vector<std::string>, HelpBlock> blocks = HelpBlocks(page);
  if (const char* update = getenv("SPRUNG_UPDATE_CLI_DOCS"); update != nullptr && *update) {
    // From the last block of the page to the first, so the offsets before each still hold.
    std::vector<std::pair<std::vector<std::string>, HelpBlock>> by_place(blocks.begin(),
                                                                         blocks.end());
    std::sort(by_place.begin(), by_place.end(),
              [](const auto& a, const auto& b) { return a.second.begin > b.second.begin; });
    for (const auto& [verb, block] : by_place) {
      auto h = help.find(verb);
      if (h == help.end()) continue;
      page.replace(block.begin, block.end - block.begin,
                   block.end == block.begin ? h->second + "\n" : h->second);
    }
    std::ofstream(DocsPath(), std::ios::binary) << page;
    for (const auto& [verb, text] : help) {
      if (blocks.count(verb) == 0) {
        ADD_FAILURE() << "docs/cli.md has no section for 'sprung " << absl::StrJoin(verb, " ")
                      << "'; add '### sprung " << absl::StrJoin(verb, " ")
                      << "' with an empty ```help block and run again";
      }
    }
    return;
  }
  for (const auto& [verb, text] : help) {
    auto b = blocks.find(verb);
    if (b == blocks.end()) {
      ADD_FAILURE() << "docs/cli.md has no ```help block for 'sprung " << absl::StrJoin(verb, " ")
                    << "'. Its help:\n" << text;
      continue;
    }
    EXPECT_EQ(b->second.text, text)
        << "docs/cli.md's help of 'sprung " << absl::StrJoin(verb, " ")
        << "' differs from the binary's (SPRUNG_UPDATE_CLI_DOCS=1 rewrites the blocks)";
  }
  for (const auto& [verb, block] : blocks) {
    EXPECT_EQ(help.count(verb), 1u)
        << "docs/cli.md documents 'sprung " << absl::StrJoin(verb, " ") << "', which the binary lacks";
  }
}

TEST(CliReference, VerbsWithJsonOutputDocumentTheirKeys) {
  // Every verb with --json has a "| key | type |" table in its section (the schema).
  const std::string page = ReadFile(DocsPath());
  const std::map<std::vector<std::string>, HelpBlock> blocks = HelpBlocks(page);
  for (const auto& [verb, block] : blocks) {
    if (!absl::StrContains(block.text, "  --json")) continue;
    std::size_t next = page.find("\n### ", block.end);
    const std::string section = page.substr(block.end, next == std::string::npos
                                                           ? std::string::npos
                                                           : next - block.end);
    EXPECT_THAT(section, HasSubstr("| key | type |"))
        << "'sprung " << absl::StrJoin(verb, " ") << "' prints --json but docs/cli.md gives no key table";
  }
}

// What bash's completion of `line` (the words typed so far, the last one being completed)
// offers, from the script `sprung completion bash` prints.
std::vector<std::string> Complete(const std::string& script_path, const std::string& line) {
  const std::string program = absl::StrCat(
      "source '", script_path, "'; read -ra COMP_WORDS <<< \"$LINE\"; ",
      "[[ \"$LINE\" == *' ' ]] && COMP_WORDS+=(''); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); ",
      "_sprung; printf '%s\\n' \"${COMPREPLY[@]}\"");
  testing::ChildProcessOptions options;
  options.binary = "/bin/bash";
  options.args = {"-c", program};
  options.env = {{"LINE", line}};
  absl::StatusOr<testing::CommandResult> r = testing::RunCommand(options, absl::Minutes(1));
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok()) return {};
  EXPECT_EQ(r->exit.code, 0) << r->stderr_text;
  return absl::StrSplit(r->stdout_text, '\n', absl::SkipEmpty());
}

TEST(CliCompletion, BashCompletesVerbsNestedVerbsFlagsAndFiles) {
  absl::StatusOr<testing::CommandResult> r = testing::RunSprung({"completion", "bash"});
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->exit.code, 0) << r->stderr_text;
  const std::string dir = (std::filesystem::temp_directory_path() /
                           absl::StrCat("sprung-completion-", getpid()))
                              .string();
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/sprung.bash";
  std::ofstream(script) << r->stdout_text;
  std::ofstream(dir + "/run-sheet.csv") << "x\n";
  std::ofstream(dir + "/my runs.csv") << "x\n";

  // The first word: every verb of --help and nothing else.
  EXPECT_THAT(Complete(script, "sprung "), UnorderedElementsAreArray(Subcommands(Help({}))));
  EXPECT_THAT(Complete(script, "sprung ide"), ElementsAre("identify"));
  EXPECT_THAT(Complete(script, "sprung doe d"), ElementsAre("design"));
  EXPECT_THAT(Complete(script, "sprung identify --th"), ElementsAre("--threads"));
  // A nested verb's own flags, not its parent's.
  EXPECT_THAT(Complete(script, "sprung doe design --l"), ElementsAre("--lhs"));
  // After a flag that takes a value, and for a positional: file names.
  EXPECT_THAT(Complete(script, absl::StrCat("sprung identify --report ", dir, "/run")),
              ElementsAre(dir + "/run-sheet.csv"));
  EXPECT_THAT(Complete(script, absl::StrCat("sprung doe analyze ", dir, "/run-")),
              ElementsAre(dir + "/run-sheet.csv"));
  // A file name with a space is one completion.
  EXPECT_THAT(Complete(script, absl::StrCat("sprung doe analyze ", dir, "/my")),
              ElementsAre(dir + "/my runs.csv"));
  // A flag that takes no value is followed by flags or files, not by a value.
  EXPECT_THAT(Complete(script, "sprung identify --json --qu"), ElementsAre("--quiet"));
  std::filesystem::remove_all(dir);
}

TEST(CliCompletion, AnUnknownShellIsAUsageErrorNamingTheKnownOne) {
  absl::StatusOr<testing::CommandResult> r = testing::RunSprung({"completion", "fish"});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->exit.code, 2);
  EXPECT_THAT(r->stderr_text, HasSubstr("shell: 'fish' is not supported (known: bash)"));
}

}  // namespace
}  // namespace sprung
