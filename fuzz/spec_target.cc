// Fuzz target: a study spec file as `sprung submit` reads it (YAML or JSON text ->
// v1::StudySpec through cli/client/proto_file.h), then the coordinator's whole validation
// (BuildStudyPlan: variables, goals, algorithm, and sim::Prepare of the evaluation input).
// Any input must end in a parsed plan or an error status: never a crash, a sanitizer report,
// an abort or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "google/protobuf/stubs/logging.h"
#include "cli/client/proto_file.h"
#include "coordinator/service/plan_builder.h"
#include "sprung/v1/studies.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Protobuf logs every invalid UTF-8 string it refuses; the refusal is the outcome.
  static const bool quiet = (google::protobuf::SetLogHandler(nullptr), true);
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  sprung::v1::StudySpec spec;
  if (!sprung::cli::ParseYamlOrJson(text, "fuzz", &spec).ok()) return 0;
  // The plan (or the error) is thrown away: the outcome is checked by the sanitizers.
  (void)sprung::coordinator::BuildStudyPlan(spec, "fuzz-study");
  return 0;
}
