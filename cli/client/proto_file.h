// Reading protobuf messages from YAML or JSON files through the protobuf JSON mapping, so a
// file on disk, a gRPC client in any language and a stored spec are the same thing.
//
// YAML is converted to JSON first (yaml-cpp -> nlohmann::json), then parsed with
// google::protobuf::util::JsonStringToMessage, refusing unknown fields so a typo is named
// rather than ignored. JSON is valid YAML, so one reader serves both.
//
// YAML scalars carry no type; a plain (unquoted) scalar that reads as a number becomes a
// JSON number, true/false a boolean, null/~ a null, anything else (or any quoted scalar)
// a string. Field names may be lowerCamelCase or the proto's snake_case.
// Pure functions; thread-safe.
#ifndef SPRUNG_CLI_CLIENT_PROTO_FILE_H_
#define SPRUNG_CLI_CLIENT_PROTO_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "google/protobuf/message.h"
#include "nlohmann/json.hpp"

namespace sprung::cli {

// YAML (or JSON) text -> JSON value. INVALID_ARGUMENT with "<source>:<line>:<column>: ..."
// on a syntax error; `source` names the input in messages (a path, "<stdin>", ...).
absl::StatusOr<nlohmann::json> YamlToJson(const std::string& text, const std::string& source);

// JSON value -> `message` (cleared first). INVALID_ARGUMENT "<source>: ..." naming the field
// the protobuf parser refused.
absl::Status JsonToMessage(const nlohmann::json& json, const std::string& source,
                           google::protobuf::Message* message);

// YAML or JSON text -> `message`.
absl::Status ParseYamlOrJson(const std::string& text, const std::string& source,
                             google::protobuf::Message* message);

// Reads the whole file. NOT_FOUND / PERMISSION_DENIED naming the path when it cannot be read.
absl::StatusOr<std::string> ReadTextFile(const std::string& path);

// ReadTextFile + YamlToJson, for callers that look at the document before choosing a message
// type (e.g. a Scenario or a whole EvaluateRequest). A model whose `definition` is a string
// (`model: {definition: models/full_car.yaml}`) gets that file's content in its place, the
// path read relative to this file's folder (InlineDefinitionFiles), so a study names a model
// written once.
absl::StatusOr<nlohmann::json> ReadYamlOrJsonFile(const std::string& path);

// The file inclusion of ReadYamlOrJsonFile on a document read from `path`, at any depth.
// Errors name `path` and the included file.
absl::Status InlineDefinitionFiles(nlohmann::json* document, const std::string& path);

// ReadYamlOrJsonFile + JsonToMessage.
absl::Status ReadMessageFile(const std::string& path, google::protobuf::Message* message);

// `message` -> JSON text with the proto field names and every field printed (stable keys for
// scripts).
std::string MessageToJson(const google::protobuf::Message& message);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_CLIENT_PROTO_FILE_H_
