// Where the dashboard's built assets (web/CMakeLists.txt: index.html, dashboard.js,
// dashboard.css, vendor/chart.umd.js) are, and the self-contained report page made of them.
// Thread-safe.
#ifndef SPRUNG_COORDINATOR_HTTP_VIEW_WEB_ASSETS_H_
#define SPRUNG_COORDINATOR_HTTP_VIEW_WEB_ASSETS_H_

#include <string>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace sprung::view {

// The first directory holding index.html and vendor/chart.umd.js among: $SPRUNG_WEB_ROOT,
// <binary dir>/../share/sprung/web (the build tree, build/coordinator/sprung-coordinator ->
// build/share/sprung/web, and an installed tree alike) and /usr/share/sprung/web.
// "" when none has them.
std::string DefaultWebRoot();

// NOT_FOUND naming the directory when it lacks the assets.
absl::Status CheckWebRoot(const std::string& web_root);

// One HTML file with the stylesheet, Chart.js, the dashboard script and `bundle` (a
// StudyBundle plus "generated_at_ms") inlined, so it opens anywhere without a network.
// NOT_FOUND / FAILED_PRECONDITION when an asset cannot be read.
absl::StatusOr<std::string> ReportHtml(const std::string& web_root, const nlohmann::json& bundle);

// JSON text safe inside a <script> element: "</" becomes "<\/" and U+2028/9 are escaped.
std::string JsonForScript(const nlohmann::json& value);

}  // namespace sprung::view

#endif  // SPRUNG_COORDINATOR_HTTP_VIEW_WEB_ASSETS_H_
