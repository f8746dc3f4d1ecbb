# What the dashboard and `sprung report` show of a study, as one JSON bundle built from the
# Studies wire types, and the self-contained report page around it. Shared by the
# coordinator's HTTP API (coordinator/http) and the CLI (cli/report_verb.cc); the study,
# front and evaluation JSON keys are the CLI's --json keys (proto/json/study_json.h).
sprung_folder_library(sprung_study_view LIBS sprung_proto_json sprung_analysis sprung_proto
  nlohmann_json::nlohmann_json absl::strings absl::time Boost::headers Threads::Threads)
