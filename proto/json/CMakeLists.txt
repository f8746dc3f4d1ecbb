# The JSON views of the Studies wire types (study_json.h): a leaf that the CLI and the
# coordinator's HTTP API share.
sprung_folder_library(sprung_proto_json LIBS sprung_proto nlohmann_json::nlohmann_json absl::strings)
