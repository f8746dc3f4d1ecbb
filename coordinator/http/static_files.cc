#include "coordinator/http/static_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/match.h"

namespace sprung::http {

namespace fs = std::filesystem;

std::string ContentTypeFor(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".md" || ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

HttpResponse ServeStaticFile(const std::string& web_root, const std::string& request_path) {
  const HttpResponse not_found{404, "text/plain; charset=utf-8", "not found\n", {}};
  if (web_root.empty()) return not_found;
  std::string relative = request_path == "/" ? "index.html" : request_path.substr(1);
  if (relative.empty() || absl::StrContains(relative, "..") || relative.front() == '/') {
    return not_found;
  }
  std::error_code ec;
  const fs::path root = fs::canonical(web_root, ec);
  if (ec) return not_found;
  const fs::path file = fs::weakly_canonical(root / relative, ec);
  if (ec || !fs::is_regular_file(file, ec)) return not_found;
  // Below the root after resolving symlinks.
  auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  if (r != root.end()) return not_found;
  std::ifstream in(file, std::ios::binary);
  if (!in) return not_found;
  std::ostringstream body;
  body << in.rdbuf();
  return HttpResponse{200, ContentTypeFor(file.string()), body.str(),
                      {{"Cache-Control", "no-cache"}}};
}

}  // namespace sprung::http
