// The shell commands a Markdown page shows its reader, for tests that run them as printed.
//
//   for (const DocCommand& c : DocCommands(readme, "Using it")) Run(c.text);
//
// A command is a line of a fenced block tagged `sh` (lines ending in a backslash continue it;
// comment lines and blank lines are skipped), or a line starting with "$ " in any fenced block,
// whose following lines up to the next "$ " line or the fence are what it prints. Pure
// functions; thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_DOC_COMMANDS_H_
#define SPRUNG_TESTS_SUPPORT_DOC_COMMANDS_H_

#include <string>
#include <vector>

namespace sprung::testing {

struct DocCommand {
  int line = 0;                              // 1-based line of the page where it starts
  std::string text;                          // as bash should run it, continuations joined
  std::vector<std::string> expected_output;  // "$ " commands: the lines shown below them
};

// The commands of `markdown`, in page order. A non-empty `section` keeps only those under the
// heading of that title (any level) up to the next heading of the same or a higher level.
std::vector<DocCommand> DocCommands(const std::string& markdown, const std::string& section);

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_DOC_COMMANDS_H_
