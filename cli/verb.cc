#include "cli/verb.h"

#include <cstdlib>
#include <iostream>

namespace sprung::cli {

int Fail(std::string_view verb, const absl::Status& status, int code) {
  std::cerr << "sprung " << verb << ": " << status.message() << "\n";
  return code;
}

std::string EnvOr(const char* name, std::string fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::string(value) : std::move(fallback);
}

}  // namespace sprung::cli
