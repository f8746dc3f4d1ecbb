#include "coordinator/http/view/web_assets.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "common/status_macros.h"

namespace sprung::view {

namespace {

namespace fs = std::filesystem;

bool HasAssets(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "index.html", ec) &&
         fs::is_regular_file(dir / "vendor" / "chart.umd.js", ec);
}

absl::StatusOr<std::string> ReadAsset(const std::string& web_root, const std::string& name) {
  const fs::path path = fs::path(web_root) / name;
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("web root: cannot read ", path.string()));
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// A script's text may not contain "</script"; the library's and ours do not, but make sure.
std::string ForScriptElement(const std::string& code) {
  return absl::StrReplaceAll(code, {{"</script", "<\\/script"}});
}

}  // namespace

std::string DefaultWebRoot() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SPRUNG_WEB_ROOT"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path().parent_path() / "share" / "sprung" / "web");
  }
  candidates.emplace_back("/usr/share/sprung/web");
  for (const auto& c : candidates) {
    if (HasAssets(c)) return fs::weakly_canonical(c, ec).string();
  }
  return "";
}

absl::Status CheckWebRoot(const std::string& web_root) {
  if (web_root.empty()) {
    return absl::NotFoundError(
        "web root: no dashboard assets found (build the sprung_web target, or set "
        "SPRUNG_WEB_ROOT / --web-root to a directory with index.html and vendor/chart.umd.js)");
  }
  if (!HasAssets(web_root)) {
    return absl::NotFoundError(absl::StrCat(
        "web root: ", web_root, " has no index.html and vendor/chart.umd.js (build sprung_web)"));
  }
  return absl::OkStatus();
}

std::string JsonForScript(const nlohmann::json& value) {
  return absl::StrReplaceAll(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                             {{"</", "<\\/"}, {"\xE2\x80\xA8", "\\u2028"},
                              {"\xE2\x80\xA9", "\\u2029"}});
}

absl::StatusOr<std::string> ReportHtml(const std::string& web_root,
                                       const nlohmann::json& bundle) {
  if (absl::Status s = CheckWebRoot(web_root); !s.ok()) return s;
  SPRUNG_ASSIGN_OR_RETURN(auto css, ReadAsset(web_root, "dashboard.css"));
  SPRUNG_ASSIGN_OR_RETURN(auto chart, ReadAsset(web_root, "vendor/chart.umd.js"));
  SPRUNG_ASSIGN_OR_RETURN(auto dashboard, ReadAsset(web_root, "dashboard.js"));
  std::string title = "Sprung report";
  if (bundle.contains("study") && bundle["study"].contains("name")) {
    title = absl::StrCat("Sprung report: ", bundle["study"]["name"].get<std::string>());
  }
  // The title goes into HTML text: escape what HTML would read as markup.
  title = absl::StrReplaceAll(title, {{"&", "&amp;"}, {"<", "&lt;"}, {">", "&gt;"}});
  return absl::StrCat(
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>", title,
      "</title>\n<style>\n", css,
      "\n</style>\n</head>\n<body>\n<header><span>Sprung report"
      "</span> <span id=\"status-line\"></span></header>\n<main id=\"app\"></main>\n"
      "<script>\n",
      ForScriptElement(chart),
      "\n</script>\n<script>\nwindow.SPRUNG_REPORT = ", JsonForScript(bundle),
      ";\n</script>\n<script>\n", ForScriptElement(dashboard), "\n</script>\n</body>\n</html>\n");
}

}  // namespace sprung::view
