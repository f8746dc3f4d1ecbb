// Reads JSON written by this folder (result_json.h, resume_json.h) back into structs, keeping
// the first error as "<path>: <what>" (paths like "steps[2].parameters[0].value"); reads after
// an error return defaults, so a parse reads straight through and checks status() once at the
// end. Thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_JSON_READER_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_JSON_READER_H_

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator::identification {

class JsonReader {
 public:
  absl::Status status() const { return status_; }

  // The member `key` of `obj` (which must be an object), or nullptr after recording why not.
  const nlohmann::json* Member(const nlohmann::json& obj, const std::string& path,
                               const std::string& key) {
    if (!obj.is_object()) {
      Fail(path, "not an object");
      return nullptr;
    }
    const auto it = obj.find(key);
    if (it == obj.end()) {
      Fail(Join(path, key), "missing");
      return nullptr;
    }
    return &*it;
  }

  // null (what Number() writes for NaN and infinities) reads back as NaN.
  double Double(const nlohmann::json& v, const std::string& path) {
    if (v.is_null()) return std::nan("");
    if (v.is_number()) return v.get<double>();
    Fail(path, "not a number");
    return 0.0;
  }
  int Int(const nlohmann::json& v, const std::string& path) {
    if (v.is_number_integer()) return v.get<int>();
    Fail(path, "not an integer");
    return 0;
  }
  bool Bool(const nlohmann::json& v, const std::string& path) {
    if (v.is_boolean()) return v.get<bool>();
    Fail(path, "not a boolean");
    return false;
  }
  std::string String(const nlohmann::json& v, const std::string& path) {
    if (v.is_string()) return v.get<std::string>();
    Fail(path, "not a string");
    return "";
  }

  // The same on a member.
  double Double(const nlohmann::json& obj, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(obj, path, key);
    return v ? Double(*v, Join(path, key)) : 0.0;
  }
  int Int(const nlohmann::json& obj, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(obj, path, key);
    return v ? Int(*v, Join(path, key)) : 0;
  }
  bool Bool(const nlohmann::json& obj, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(obj, path, key);
    return v ? Bool(*v, Join(path, key)) : false;
  }
  std::string String(const nlohmann::json& obj, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(obj, path, key);
    return v ? String(*v, Join(path, key)) : "";
  }

  // Calls read(element, "<path>[i]") for every element of the array member `key`.
  template <typename F>
  void Array(const nlohmann::json& obj, const std::string& path, const char* key, F read) {
    const nlohmann::json* v = Member(obj, path, key);
    if (v == nullptr) return;
    const std::string at = Join(path, key);
    if (!v->is_array()) return Fail(at, "not an array");
    for (std::size_t i = 0; i < v->size() && status_.ok(); ++i) {
      read((*v)[i], absl::StrCat(at, "[", i, "]"));
    }
  }
  std::vector<double> Doubles(const nlohmann::json& v, const std::string& path) {
    std::vector<double> out;
    if (!v.is_array()) {
      Fail(path, "not an array");
      return out;
    }
    for (std::size_t i = 0; i < v.size() && status_.ok(); ++i) {
      out.push_back(Double(v[i], absl::StrCat(path, "[", i, "]")));
    }
    return out;
  }
  std::vector<double> Doubles(const nlohmann::json& obj, const std::string& path,
                              const char* key) {
    const nlohmann::json* v = Member(obj, path, key);
    return v ? Doubles(*v, Join(path, key)) : std::vector<double>();
  }
  std::vector<std::string> Strings(const nlohmann::json& obj, const std::string& path,
                                   const char* key) {
    std::vector<std::string> out;
    Array(obj, path, key, [&](const nlohmann::json& v, const std::string& at) {
      out.push_back(String(v, at));
    });
    return out;
  }
  // An object member of numbers ({name: value}), in key order.
  std::vector<std::pair<std::string, double>> NumberMap(const nlohmann::json& obj,
                                                        const std::string& path,
                                                        const char* key) {
    std::vector<std::pair<std::string, double>> out;
    const nlohmann::json* v = Member(obj, path, key);
    if (v == nullptr) return out;
    const std::string at = Join(path, key);
    if (!v->is_object()) {
      Fail(at, "not an object");
      return out;
    }
    for (const auto& [name, value] : v->items()) {
      out.emplace_back(name, Double(value, Join(at, name)));
    }
    return out;
  }

  void Invalid(const std::string& path, const std::string& what) { Fail(path, what); }

 private:
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : absl::StrCat(path, ".", key);
  }
  void Fail(const std::string& path, const std::string& what) {
    if (status_.ok()) status_ = absl::InvalidArgumentError(absl::StrCat(path, ": ", what));
  }

  absl::Status status_;
};

// NaN and infinities are not JSON: null (JsonReader reads it back as NaN).
inline nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_JSON_READER_H_
