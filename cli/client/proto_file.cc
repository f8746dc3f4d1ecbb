#include "cli/client/proto_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "google/protobuf/util/json_util.h"
#include "yaml-cpp/yaml.h"

namespace sprung::cli {
namespace {

// A plain YAML scalar -> the JSON value a reader would expect. Integers stay integers so
// int64 fields keep every digit; hex, octal and YAML 1.1 forms like "yes" stay strings.
nlohmann::json PlainScalar(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") {
    return nullptr;
  }
  int64_t integer = 0;
  if (text.find_first_of(".eE") == std::string::npos && absl::SimpleAtoi(text, &integer)) {
    return integer;
  }
  double number = 0.0;
  // SimpleAtod accepts "inf"/"nan"; leave those as strings, which the JSON mapping reads
  // as "Infinity"/"NaN" only when spelled so, and otherwise names the field.
  if (absl::SimpleAtod(text, &number) && std::isfinite(number)) return number;
  return text;
}

absl::StatusOr<nlohmann::json> NodeToJson(const YAML::Node& node, const std::string& source) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      // Tag "!" marks a quoted scalar: the author asked for a string.
      if (node.Tag() == "!") return node.Scalar();
      return PlainScalar(node.Scalar());
    case YAML::NodeType::Sequence: {
      nlohmann::json array = nlohmann::json::array();
      for (const YAML::Node& item : node) {
        SPRUNG_ASSIGN_OR_RETURN(nlohmann::json value, NodeToJson(item, source));
        array.push_back(std::move(value));
      }
      return array;
    }
    case YAML::NodeType::Map: {
      nlohmann::json object = nlohmann::json::object();
      for (const auto& entry : node) {
        if (!entry.first.IsScalar()) {
          return absl::InvalidArgumentError(absl::StrCat(source, ":", entry.first.Mark().line + 1,
                                                         ": mapping keys must be scalars"));
        }
        SPRUNG_ASSIGN_OR_RETURN(nlohmann::json value, NodeToJson(entry.second, source));
        object[entry.first.Scalar()] = std::move(value);
      }
      return object;
    }
  }
  return nullptr;
}

}  // namespace

absl::StatusOr<nlohmann::json> YamlToJson(const std::string& text, const std::string& source) {
  try {
    YAML::Node root = YAML::Load(text);
    return NodeToJson(root, source);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's what() already holds "yaml-cpp: error at line L, column C: ..."; rebuild it
    // in the compiler-style form the rest of our messages use.
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ":", e.mark.column + 1, ": ", e.msg));
  }
}

absl::Status JsonToMessage(const nlohmann::json& json, const std::string& source,
                           google::protobuf::Message* message) {
  message->Clear();
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  std::string text;
  try {
    text = json.dump();
  } catch (const nlohmann::json::exception& e) {
    // A string that is not UTF-8 (a Latin-1 file, say) cannot become JSON; this used to
    // escape as an exception and abort the CLI (found by fuzz/spec, docs/reliability.md).
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": the text is not valid UTF-8 (", e.what(), ")"));
  }
  auto status = google::protobuf::util::JsonStringToMessage(text, message, options);
  if (!status.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": not a valid ",
                                                   message->GetDescriptor()->name(), ": ",
                                                   std::string(status.message())));
  }
  return absl::OkStatus();
}

absl::Status ParseYamlOrJson(const std::string& text, const std::string& source,
                             google::protobuf::Message* message) {
  SPRUNG_ASSIGN_OR_RETURN(nlohmann::json json, YamlToJson(text, source));
  return JsonToMessage(json, source, message);
}

absl::StatusOr<std::string> ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    std::string reason = std::strerror(error);
    if (error == EACCES) return absl::PermissionDeniedError(absl::StrCat(path, ": ", reason));
    return absl::NotFoundError(absl::StrCat(path, ": ", reason));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat(path, ": read error"));
  return buffer.str();
}

absl::Status InlineDefinitionFiles(nlohmann::json* node, const std::string& path) {
  if (node->is_array()) {
    for (nlohmann::json& item : *node) {
      if (absl::Status s = InlineDefinitionFiles(&item, path); !s.ok()) return s;
    }
    return absl::OkStatus();
  }
  if (!node->is_object()) return absl::OkStatus();
  for (auto& [key, value] : node->items()) {
    if (key == "model" && value.is_object() && value.contains("definition") &&
        value["definition"].is_string()) {
      const std::filesystem::path file =
          std::filesystem::path(path).parent_path() / value["definition"].get<std::string>();
      // The included file is read as it is: includes do not nest (a file naming itself would
      // recurse for ever).
      absl::StatusOr<std::string> text = ReadTextFile(file.string());
      absl::StatusOr<nlohmann::json> definition =
          text.ok() ? YamlToJson(*text, file.string()) : absl::StatusOr<nlohmann::json>(text.status());
      if (!definition.ok()) {
        return absl::Status(definition.status().code(),
                            absl::StrCat(path, ": model.definition: ",
                                         definition.status().message()));
      }
      value["definition"] = *std::move(definition);
      continue;
    }
    if (absl::Status s = InlineDefinitionFiles(&value, path); !s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<nlohmann::json> ReadYamlOrJsonFile(const std::string& path) {
  SPRUNG_ASSIGN_OR_RETURN(std::string text, ReadTextFile(path));
  SPRUNG_ASSIGN_OR_RETURN(nlohmann::json json, YamlToJson(text, path));
  if (absl::Status s = InlineDefinitionFiles(&json, path); !s.ok()) return s;
  return json;
}

absl::Status ReadMessageFile(const std::string& path, google::protobuf::Message* message) {
  SPRUNG_ASSIGN_OR_RETURN(nlohmann::json json, ReadYamlOrJsonFile(path));
  return JsonToMessage(json, path, message);
}

std::string MessageToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string out;
  // Printing a well-formed message cannot fail; an error would leave `out` empty.
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  return out;
}

}  // namespace sprung::cli
