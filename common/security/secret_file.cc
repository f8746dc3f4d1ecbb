#include "common/security/secret_file.h"

#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::security {

absl::StatusOr<std::string> ReadSecretFile(const std::string& path, const std::string& what) {
  if (path.empty()) return absl::InvalidArgumentError(absl::StrCat(what, ": no file given"));
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrCat(what, ": cannot read '", path, "'"));
  std::ostringstream content;
  content << in.rdbuf();
  if (content.str().empty()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": '", path, "' is empty"));
  }
  return content.str();
}

absl::StatusOr<std::string> ReadSecretLine(const std::string& path, const std::string& what) {
  SPRUNG_ASSIGN_OR_RETURN(std::string content, ReadSecretFile(path, what));
  std::string line(absl::StripAsciiWhitespace(content));
  if (line.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": '", path, "' holds only whitespace"));
  }
  return line;
}

}  // namespace sprung::security
