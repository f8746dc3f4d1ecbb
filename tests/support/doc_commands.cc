#include "tests/support/doc_commands.h"

#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/strip.h"

namespace sprung::testing {
namespace {

// "## Using it" -> level 2, title "Using it"; 0 for a line that is not a heading.
int HeadingLevel(const std::string& line, std::string* title) {
  std::size_t level = 0;
  while (level < line.size() && line[level] == '#') ++level;
  if (level == 0 || level >= line.size() || line[level] != ' ') return 0;
  *title = std::string(absl::StripAsciiWhitespace(line.substr(level + 1)));
  return static_cast<int>(level);
}

}  // namespace

std::vector<DocCommand> DocCommands(const std::string& markdown, const std::string& section) {
  std::vector<DocCommand> out;
  std::istringstream in(markdown);
  bool in_section = section.empty();
  int section_level = 0;
  bool in_fence = false, shell_fence = false;
  DocCommand* shown = nullptr;  // the "$ " command whose output lines follow
  std::string pending;           // a sh line continued with a backslash
  int pending_line = 0;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (absl::StartsWith(line, "```")) {
      in_fence = !in_fence;
      shell_fence = in_fence && absl::StripAsciiWhitespace(line.substr(3)) == "sh";
      shown = nullptr;
      continue;
    }
    if (!in_fence) {
      std::string title;
      const int level = HeadingLevel(line, &title);
      if (level > 0 && !section.empty()) {
        if (title == section) {
          in_section = true;
          section_level = level;
        } else if (in_section && level <= section_level) {
          in_section = false;
        }
      }
      continue;
    }
    if (!in_section) continue;
    if (absl::StartsWith(line, "$ ")) {
      out.push_back({number, line.substr(2), {}});
      shown = &out.back();
      continue;
    }
    if (shown != nullptr) {
      shown->expected_output.push_back(line);
      continue;
    }
    if (!shell_fence) continue;
    const std::string stripped(absl::StripAsciiWhitespace(line));
    if (pending.empty() && (stripped.empty() || absl::StartsWith(stripped, "#"))) continue;
    if (pending.empty()) pending_line = number;
    if (absl::EndsWith(stripped, "\\")) {
      pending += std::string(absl::StripTrailingAsciiWhitespace(absl::StripSuffix(stripped, "\\")));
      pending += " ";
      continue;
    }
    pending += std::string(stripped);
    out.push_back({pending_line, pending, {}});
    pending.clear();
  }
  return out;
}

}  // namespace sprung::testing
