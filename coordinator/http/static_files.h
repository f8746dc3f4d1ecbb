// Serving the dashboard's files from its web root: "/" is index.html, other paths map to
// files below the root (never above it: ".." segments and symlinks leaving the root are
// refused), with a content type by extension. Thread-safe (reads the disk on every call, so
// rebuilt assets show without a restart).
#ifndef SPRUNG_COORDINATOR_HTTP_STATIC_FILES_H_
#define SPRUNG_COORDINATOR_HTTP_STATIC_FILES_H_

#include <string>

#include "coordinator/http/http_server.h"

namespace sprung::http {

// "text/html; charset=utf-8" for .html, ... "application/octet-stream" otherwise.
std::string ContentTypeFor(const std::string& path);

// 200 with the file, 404 when missing or outside the root.
HttpResponse ServeStaticFile(const std::string& web_root, const std::string& request_path);

}  // namespace sprung::http

#endif  // SPRUNG_COORDINATOR_HTTP_STATIC_FILES_H_
