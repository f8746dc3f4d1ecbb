// sprung models: the catalogue (models, force elements, excitations, metric kinds), from this
// build's worker/sim or, with --worker, from a running worker.
//
// --json prints the ListModelsResponse through the protobuf JSON mapping (proto field names,
// every field present), the same document a gRPC client of ListModels sees.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "cli/client/proto_file.h"
#include "cli/verbs.h"
#include "cli/worker_client.h"
#include "common/text/suggest.h"
#include "common/version/version.h"
#include "worker/service/convert.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/models/builtin_definitions.h"

namespace sprung::cli {
namespace {

struct ModelsFlags {
  std::string name;  // only this model (or type) when set
  std::string show;  // print this built-in's definition file
  std::string worker;
  bool json = false;
  bool brief = false;
};

// One line per model and one line per kind of type: what a first look needs.
void PrintBrief(const v1::ListModelsResponse& catalogue, std::ostream& out) {
  std::size_t width = 0;
  for (const auto& m : catalogue.models()) width = std::max(width, m.name().size());
  for (const auto& m : catalogue.models()) {
    out << absl::StrFormat("%-*s  %-7s  %2d parameters  %2d outputs\n", static_cast<int>(width),
                           m.name(), m.dynamic() ? "dynamic" : "static", m.parameters_size(),
                           m.outputs_size());
  }
  auto names = [](const google::protobuf::RepeatedPtrField<v1::TypeInfo>& types) {
    std::vector<std::string> out;
    for (const auto& t : types) out.push_back(t.name());
    return absl::StrJoin(out, ", ");
  };
  out << "force elements: " << names(catalogue.element_types()) << "\n";
  out << "excitations:    " << names(catalogue.excitation_types()) << "\n";
  out << "metric kinds:   " << names(catalogue.metric_kinds()) << "\n";
}

void PrintParameters(const google::protobuf::RepeatedPtrField<v1::ParameterInfo>& parameters,
                     std::ostream& out) {
  if (parameters.empty()) return;
  std::size_t width = 4;
  for (const auto& p : parameters) width = std::max(width, p.name().size());
  const int w = static_cast<int>(width);
  out << absl::StrFormat("    %-*s  %-8s %12s %12s %12s  %s\n", w, "name", "unit", "default", "min",
                         "max", "description");
  // Bounds at the end of the double range mean "unbounded"; print them as such.
  auto bound = [](double v) {
    return std::abs(v) >= 1e300 ? std::string(v > 0 ? "inf" : "-inf") : absl::StrFormat("%.6g", v);
  };
  for (const auto& p : parameters) {
    out << absl::StrFormat("    %-*s  %-8s %12.6g %12s %12s  %s\n", w, p.name(), p.unit(),
                           p.default_value(), bound(p.min()), bound(p.max()), p.description());
  }
}

void PrintModel(const v1::ModelInfo& model, std::ostream& out) {
  out << model.name() << (model.dynamic() ? "  (dynamic)" : "  (static)") << "  "
      << model.description() << "\n";
  PrintParameters(model.parameters(), out);
  std::vector<std::string> outputs;
  for (const auto& o : model.outputs()) outputs.push_back(o.name() + " [" + o.unit() + "]");
  out << "  outputs: " << absl::StrJoin(outputs, ", ") << "\n";
  if (!model.input_channels().empty()) {
    out << "  inputs: " << absl::StrJoin(model.input_channels(), ", ") << "\n";
  }
  for (const auto& c : model.connections()) {
    out << "  connection " << c.name() << ": " << absl::StrJoin(c.default_elements(), ", ") << "\n";
  }
}

void PrintTypes(const char* heading, const google::protobuf::RepeatedPtrField<v1::TypeInfo>& types,
                const std::string& only, std::ostream& out) {
  bool printed_heading = false;
  for (const auto& t : types) {
    if (!only.empty() && t.name() != only) continue;
    if (!printed_heading) out << "\n" << heading << ":\n";
    printed_heading = true;
    out << "  " << t.name() << "  " << t.description() << "\n";
    if (!only.empty()) PrintParameters(t.parameters(), out);
  }
}

// The built-in's definition file as shipped (models/NAME.yaml, comments included): a start for
// a model of one's own (docs/models.md, "Writing a model").
int ShowDefinition(const ModelsFlags& flags) {
  if (!flags.worker.empty() || flags.json || flags.brief || !flags.name.empty()) {
    return Fail("models",
                absl::InvalidArgumentError("--show: prints this build's definition file; give "
                                           "it alone (no NAME, --worker, --json or --brief)"),
                kExitUsage);
  }
  std::vector<std::string> known;
  for (const sim::DefinitionFile& file : sim::BuiltinDefinitionFiles()) {
    std::string name = file.name;
    name = name.substr(0, name.rfind('.'));
    if (name == flags.show) {
      std::cout << file.text;
      return kExitOk;
    }
    known.push_back(name);
  }
  return Fail("models",
              absl::NotFoundError(
                  absl::StrCat("--show: ", text::UnknownNameMessage("built-in vehicle", flags.show,
                                                                    known))),
              kExitUsage);
}

int RunModels(const ModelsFlags& flags) {
  if (!flags.show.empty()) return ShowDefinition(flags);
  v1::ListModelsResponse catalogue;
  if (flags.worker.empty()) {
    catalogue = worker::ToProto(sim::GetCatalogue());
  } else {
    WorkerClient client(flags.worker);
    absl::StatusOr<v1::ListModelsResponse> remote = client.ListModels(absl::Seconds(30));
    if (!remote.ok()) return Fail("models", remote.status(), kExitFailure);
    catalogue = *std::move(remote);
  }
  if (!flags.name.empty()) {
    // Keep only what the name matches, so --json of one model is as small as the table.
    v1::ListModelsResponse filtered;
    for (const auto& m : catalogue.models()) {
      if (m.name() == flags.name) *filtered.add_models() = m;
    }
    for (const auto& t : catalogue.element_types()) {
      if (t.name() == flags.name) *filtered.add_element_types() = t;
    }
    for (const auto& t : catalogue.excitation_types()) {
      if (t.name() == flags.name) *filtered.add_excitation_types() = t;
    }
    for (const auto& t : catalogue.metric_kinds()) {
      if (t.name() == flags.name) *filtered.add_metric_kinds() = t;
    }
    if (filtered.ByteSizeLong() == 0) {
      return Fail("models",
                  absl::NotFoundError("NAME: no model, element, excitation or metric kind '" +
                                      flags.name + "'"),
                  kExitUsage);
    }
    if (catalogue.has_build()) *filtered.mutable_build() = catalogue.build();
    catalogue = std::move(filtered);
  }
  if (flags.json) {
    std::cout << MessageToJson(catalogue) << "\n";
    return kExitOk;
  }
  if (flags.brief) {  // one line per model and nothing else, for scripts
    PrintBrief(catalogue, std::cout);
    return kExitOk;
  }
  if (catalogue.has_build()) {
    const v1::BuildInfo& b = catalogue.build();
    std::cout << "worker " << flags.worker << ": "
              << VersionLine(b.program(), {b.version(), b.commit(), b.build_type()}) << "\n";
  }
  for (const auto& m : catalogue.models()) PrintModel(m, std::cout);
  PrintTypes("force elements", catalogue.element_types(), flags.name, std::cout);
  PrintTypes("excitations", catalogue.excitation_types(), flags.name, std::cout);
  PrintTypes("metric kinds", catalogue.metric_kinds(), flags.name, std::cout);
  if (flags.name.empty()) {
    std::cout << "\n`sprung models NAME` shows one model, element, excitation or metric kind "
                 "with its parameters.\n";
  }
  return kExitOk;
}

}  // namespace

Verb AddModelsVerb(CLI::App& app) {
  auto flags = std::make_shared<ModelsFlags>();
  CLI::App* command = app.add_subcommand("models", "list the model catalogue");
  command->add_option("name", flags->name, "only this model, element, excitation or metric kind");
  command->add_option("--worker", flags->worker, "ask this worker (HOST:PORT) instead of the CLI");
  command->add_flag("--json", flags->json, "print the ListModelsResponse as JSON");
  command->add_flag("--brief", flags->brief, "one line per model, one per list of types");
  command->add_option("--show", flags->show,
                      "print a built-in vehicle's definition (YAML) to copy and edit");
  return {command, [flags] { return RunModels(*flags); }};
}

}  // namespace sprung::cli
