#include "storage/postgres/pg_codec.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/status_macros.h"
#include "nlohmann/json.hpp"

namespace sprung::storage::pg {
namespace {

void AppendDouble(double v, std::string* out) {
  if (std::isnan(v)) {
    out->append("NaN");
  } else if (std::isinf(v)) {
    out->append(v > 0 ? "Infinity" : "-Infinity");
  } else {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
    out->append(buffer, end);
  }
}

// Splits '{a,b,c}' into its elements; '{}' has none.
absl::StatusOr<std::vector<std::string_view>> ArrayElements(std::string_view text) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') {
    return absl::InternalError(
        absl::StrCat("not an array literal: ", std::string(text.substr(0, 80))));
  }
  text = text.substr(1, text.size() - 2);
  std::vector<std::string_view> out;
  if (text.empty()) return out;
  // This Abseil's string_view is its own type, not std::string_view.
  for (absl::string_view piece : absl::StrSplit(absl::string_view(text.data(), text.size()), ',')) {
    out.emplace_back(piece.data(), piece.size());
  }
  return out;
}

}  // namespace

std::string Float8ArrayLiteral(const std::vector<double>& values) {
  std::string out = "{";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out.push_back(',');
    AppendDouble(values[i], &out);
  }
  out.push_back('}');
  return out;
}

std::string Int64ArrayLiteral(const std::vector<int64_t>& values) {
  std::string out = "{";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out.push_back(',');
    absl::StrAppend(&out, values[i]);
  }
  out.push_back('}');
  return out;
}

std::string TextArrayLiteral(const std::vector<std::optional<std::string>>& values) {
  std::string out = "{";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out.push_back(',');
    if (!values[i].has_value()) {
      out.append("NULL");
      continue;
    }
    out.push_back('"');
    for (char c : *values[i]) {
      if (c == '"' || c == '\\') out.push_back('\\');
      out.push_back(c);
    }
    out.push_back('"');
  }
  out.push_back('}');
  return out;
}

absl::StatusOr<std::vector<double>> ParseFloat8Array(std::string_view text) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::string_view> elements, ArrayElements(text));
  std::vector<double> out;
  out.reserve(elements.size());
  for (std::string_view element : elements) {
    if (element == "NaN") {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (element == "Infinity") {
      out.push_back(std::numeric_limits<double>::infinity());
    } else if (element == "-Infinity") {
      out.push_back(-std::numeric_limits<double>::infinity());
    } else {
      double v = 0;
      auto [end, ec] = std::from_chars(element.data(), element.data() + element.size(), v);
      if (ec != std::errc() || end != element.data() + element.size()) {
        return absl::InternalError(
            absl::StrCat("bad float8 array element: ", std::string(element)));
      }
      out.push_back(v);
    }
  }
  return out;
}

absl::StatusOr<std::vector<int64_t>> ParseInt64Array(std::string_view text) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::string_view> elements, ArrayElements(text));
  std::vector<int64_t> out;
  out.reserve(elements.size());
  for (std::string_view element : elements) {
    int64_t v = 0;
    auto [end, ec] = std::from_chars(element.data(), element.data() + element.size(), v);
    if (ec != std::errc() || end != element.data() + element.size()) {
      return absl::InternalError(absl::StrCat("bad bigint array element: ", std::string(element)));
    }
    out.push_back(v);
  }
  return out;
}

absl::StatusOr<std::string> DoubleMapToJson(const std::map<std::string, double>& values) {
  nlohmann::json json = nlohmann::json::object();
  for (const auto& [name, v] : values) {
    if (std::isnan(v)) {
      json[name] = "NaN";
    } else if (std::isinf(v)) {
      json[name] = v > 0 ? "Infinity" : "-Infinity";
    } else {
      json[name] = v;
    }
  }
  try {
    return json.dump();
  } catch (const nlohmann::json::exception& e) {  // invalid UTF-8 in a name
    return absl::InvalidArgumentError(absl::StrCat("cannot encode names as JSON: ", e.what()));
  }
}

absl::StatusOr<std::map<std::string, double>> DoubleMapFromJson(std::string_view text) {
  nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) return absl::InternalError("stored map is not a JSON object");
  std::map<std::string, double> out;
  for (const auto& [name, value] : json.items()) {
    if (value.is_number()) {
      out[name] = value.get<double>();
    } else if (value == "NaN") {
      out[name] = std::numeric_limits<double>::quiet_NaN();
    } else if (value == "Infinity") {
      out[name] = std::numeric_limits<double>::infinity();
    } else if (value == "-Infinity") {
      out[name] = -std::numeric_limits<double>::infinity();
    } else {
      return absl::InternalError(
          absl::StrCat("stored map value of \"", name, "\" is not a number"));
    }
  }
  return out;
}

}  // namespace sprung::storage::pg
