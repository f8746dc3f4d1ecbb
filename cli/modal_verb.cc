// sprung modal: natural frequencies, damping ratios and mode shapes of a dynamic model's
// linear part (worker/sim/modal.h), offline.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "cli/request_flags.h"
#include "cli/verbs.h"
#include "nlohmann/json.hpp"
#include "worker/service/convert.h"
#include "worker/sim/modal.h"

namespace sprung::cli {
namespace {

struct ModalFlags {
  std::string model;
  std::vector<std::string> sets;
  bool json = false;
};

void PrintJson(const std::string& model, const sim::ModalResult& result) {
  nlohmann::json modes = nlohmann::json::array();
  for (const sim::Mode& m : result.modes) {
    modes.push_back({{"undamped_hz", m.undamped_hz},
                     {"undamped_rad_s", m.undamped_rad_s},
                     {"damped_hz", m.damped_hz},
                     {"damped_rad_s", 2.0 * std::numbers::pi * m.damped_hz},
                     {"damping_ratio", m.damping_ratio},
                     {"shape", m.shape}});
  }
  nlohmann::json out = {{"model", model}, {"dofs", result.dofs}, {"modes", std::move(modes)}};
  std::cout << out.dump(2) << "\n";
}

void PrintTable(const sim::ModalResult& result) {
  std::cout << absl::StrFormat("%-4s %12s %12s %12s %10s   shape (%s)\n", "mode", "f_n [Hz]",
                               "w_n [rad/s]", "f_d [Hz]", "zeta", absl::StrJoin(result.dofs, ", "));
  for (std::size_t i = 0; i < result.modes.size(); ++i) {
    const sim::Mode& m = result.modes[i];
    std::string shape;
    for (double v : m.shape) shape += absl::StrFormat(" %+8.4f", v);
    std::cout << absl::StrFormat("%-4d %12.4f %12.4f %12.4f %10.4f  %s\n", i + 1, m.undamped_hz,
                                 m.undamped_rad_s, m.damped_hz, m.damping_ratio, shape);
  }
}

int RunModal(const ModalFlags& flags) {
  std::map<std::string, double> overrides;
  for (const std::string& text : flags.sets) {
    absl::StatusOr<std::pair<std::string, double>> kv = ParseAssignment("--set", text);
    if (!kv.ok()) return Fail("modal", kv.status(), kExitUsage);
    overrides[kv->first] = kv->second;
  }
  v1::ModelSpec spec;
  if (absl::Status s = SetModelFlag(flags.model, &spec); !s.ok()) {
    return Fail("modal", s, kExitFailure);
  }
  const sim::ModelSpec model = worker::ToSim(spec);
  absl::StatusOr<sim::ModalResult> result = sim::ModalAnalysis(model, overrides);
  if (!result.ok()) return Fail("modal", result.status(), kExitFailure);
  if (flags.json) {
    PrintJson(spec.has_definition() ? spec.definition().name() : flags.model, *result);
  } else {
    PrintTable(*result);
  }
  return kExitOk;
}

}  // namespace

Verb AddModalVerb(CLI::App& app) {
  auto flags = std::make_shared<ModalFlags>();
  CLI::App* command = app.add_subcommand("modal", "natural frequencies and mode shapes");
  command->add_option("--model", flags->model,
                      "dynamic model topology, or a model definition file (.yaml, .json)")
      ->required();
  command->add_option("--set", flags->sets, "parameter override NAME=VALUE (repeatable)")
      ->allow_extra_args(false);
  command->add_flag("--json", flags->json, "print JSON instead of a table");
  return {command, [flags] { return RunModal(*flags); }};
}

}  // namespace sprung::cli
