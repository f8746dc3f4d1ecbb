// Secrets (keys, certificates, tokens) are read from files so they never appear on a command
// line or in a log. Errors name the file, never its content.
#ifndef SPRUNG_COMMON_SECURITY_SECRET_FILE_H_
#define SPRUNG_COMMON_SECURITY_SECRET_FILE_H_

#include <string>

#include "absl/status/statusor.h"

namespace sprung::security {

// The whole file. `what` names the flag or setting in errors ("--tls-key: cannot read ...").
// INVALID_ARGUMENT when the file is missing, unreadable or empty.
absl::StatusOr<std::string> ReadSecretFile(const std::string& path, const std::string& what);

// The same with surrounding whitespace removed (a token file usually ends in a newline).
absl::StatusOr<std::string> ReadSecretLine(const std::string& path, const std::string& what);

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_SECRET_FILE_H_
