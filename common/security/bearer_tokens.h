// Bearer-token authentication: a server holds a table of tokens, each naming the client (the
// owner of the studies it creates); a client sends "authorization: Bearer <token>" with every
// call. Tokens live in files (one "<owner> <token>" per line, '#' comments), never on command
// lines or in logs.
#ifndef SPRUNG_COMMON_SECURITY_BEARER_TOKENS_H_
#define SPRUNG_COMMON_SECURITY_BEARER_TOKENS_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "grpcpp/support/string_ref.h"

namespace sprung::security {

inline constexpr char kAuthorizationKey[] = "authorization";
// Tokens shorter than this are refused when a table is loaded: guessable secrets are worse
// than none because they look like protection.
inline constexpr std::size_t kMinTokenLength = 16;

class TokenTable {
 public:
  // Parses "<owner> <token>" lines. INVALID_ARGUMENT naming `what` and the line number for a
  // malformed line, an owner with characters outside [A-Za-z0-9._@-], a short or repeated token.
  static absl::StatusOr<TokenTable> Parse(const std::string& text, const std::string& what);
  static absl::StatusOr<TokenTable> Load(const std::string& path, const std::string& what);

  // The owner whose token the call carries. UNAUTHENTICATED when the header is missing, not a
  // bearer token, or unknown; the message never repeats the token.
  absl::StatusOr<std::string> Authenticate(
      const std::multimap<grpc::string_ref, grpc::string_ref>& client_metadata) const;
  // The same for the value of an HTTP Authorization header (empty: missing).
  absl::StatusOr<std::string> AuthenticateHeader(absl::string_view value) const;

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string owner;
    std::string token;
  };
  std::vector<Entry> entries_;
};

// The client's token from SPRUNG_TOKEN_FILE (preferred) or SPRUNG_TOKEN; empty when neither is
// set. INVALID_ARGUMENT when the file cannot be read.
absl::StatusOr<std::string> ClientTokenFromEnvironment();

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_BEARER_TOKENS_H_
