#include "common/version/version.h"

namespace sprung {
namespace version_info {
extern const char kVersion[];
extern const char kCommit[];
extern const char kBuildType[];
}  // namespace version_info

const BuildVersion& ThisBuild() {
  static const auto* build = new BuildVersion{version_info::kVersion, version_info::kCommit,
                                              version_info::kBuildType};
  return *build;
}

std::string VersionLine(const std::string& program) { return VersionLine(program, ThisBuild()); }

std::string VersionLine(const std::string& program, const BuildVersion& b) {
  return program + " " + b.version + " (commit " + b.commit + ", " + b.build_type + ")";
}

}  // namespace sprung
