#include "common/security/bearer_tokens.h"

#include <cstdlib>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/security/secret_file.h"
#include "common/status_macros.h"

namespace sprung::security {
namespace {

bool ValidOwner(const std::string& owner) {
  for (char c : owner) {
    if (!absl::ascii_isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' &&
        c != '@' && c != '-') {
      return false;
    }
  }
  return !owner.empty();
}

// Compares every byte whatever the first difference, so the time taken says nothing about how
// much of a guessed token was right.
bool ConstantTimeEqual(const std::string& a, const grpc::string_ref& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b.data()[i]);
  }
  return diff == 0;
}

}  // namespace

absl::StatusOr<TokenTable> TokenTable::Parse(const std::string& text, const std::string& what) {
  TokenTable table;
  int line_number = 0;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_number;
    const std::string line(absl::StripAsciiWhitespace(raw));
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    const std::string where = absl::StrCat(what, ": line ", line_number);
    if (fields.size() != 2) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": expected '<owner> <token>', got ", fields.size(), " fields"));
    }
    if (!ValidOwner(fields[0])) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": owner '", fields[0], "' may use only letters, digits and . _ @ -"));
    }
    if (fields[1].size() < kMinTokenLength) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": token of owner '", fields[0],
                                                     "' is shorter than ", kMinTokenLength,
                                                     " characters"));
    }
    for (const Entry& e : table.entries_) {
      if (e.token == fields[1]) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": token of owner '", fields[0], "' repeats the token of '",
                         e.owner, "'"));
      }
    }
    table.entries_.push_back(Entry{fields[0], fields[1]});
  }
  if (table.entries_.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": no tokens in the file"));
  }
  return table;
}

absl::StatusOr<TokenTable> TokenTable::Load(const std::string& path, const std::string& what) {
  SPRUNG_ASSIGN_OR_RETURN(std::string text, ReadSecretFile(path, what));
  return Parse(text, what);
}

absl::StatusOr<std::string> TokenTable::Authenticate(
    const std::multimap<grpc::string_ref, grpc::string_ref>& client_metadata) const {
  auto it = client_metadata.find(kAuthorizationKey);
  if (it == client_metadata.end()) return AuthenticateHeader("");
  return AuthenticateHeader(absl::string_view(it->second.data(), it->second.size()));
}

absl::StatusOr<std::string> TokenTable::AuthenticateHeader(absl::string_view value) const {
  if (value.empty()) {
    return absl::UnauthenticatedError("missing credentials: send 'authorization: Bearer <token>'");
  }
  constexpr absl::string_view kScheme = "bearer ";
  if (value.size() <= kScheme.size() || !absl::StartsWithIgnoreCase(value, kScheme)) {
    return absl::UnauthenticatedError("the authorization header is not a bearer token");
  }
  const grpc::string_ref token(value.data() + kScheme.size(), value.size() - kScheme.size());
  std::string owner;
  for (const Entry& e : entries_) {
    if (ConstantTimeEqual(e.token, token)) owner = e.owner;
  }
  if (owner.empty()) return absl::UnauthenticatedError("invalid bearer token");
  return owner;
}

absl::StatusOr<std::string> ClientTokenFromEnvironment() {
  if (const char* file = std::getenv("SPRUNG_TOKEN_FILE"); file != nullptr && *file != '\0') {
    return ReadSecretLine(file, "SPRUNG_TOKEN_FILE");
  }
  if (const char* token = std::getenv("SPRUNG_TOKEN"); token != nullptr) {
    return std::string(absl::StripAsciiWhitespace(token));
  }
  return std::string();
}

}  // namespace sprung::security
