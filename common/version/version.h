// What a binary was built from, for `--version` and for reports that must say which build
// answered: the project version (CMakeLists.txt), the source commit at build time (12 hex
// digits, "-dirty" when tracked files had changes, "unknown" outside a git checkout) and the
// CMake build type. Constant for the life of the process; thread-safe.
#ifndef SPRUNG_COMMON_VERSION_VERSION_H_
#define SPRUNG_COMMON_VERSION_VERSION_H_

#include <string>

namespace sprung {

struct BuildVersion {
  std::string version;     // "0.1.0"
  std::string commit;      // "6e3e486a1b2c" or "6e3e486a1b2c-dirty" or "unknown"
  std::string build_type;  // "RelWithDebInfo", "Release", ...
};

const BuildVersion& ThisBuild();

// "<program> 0.1.0 (commit 6e3e486a1b2c, RelWithDebInfo)": what --version prints.
std::string VersionLine(const std::string& program);
// The same line for another binary's build (a worker's, as its ListModels reports it).
std::string VersionLine(const std::string& program, const BuildVersion& build);

}  // namespace sprung

#endif  // SPRUNG_COMMON_VERSION_VERSION_H_
