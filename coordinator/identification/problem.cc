#include "coordinator/identification/problem.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "coordinator/identification/effects.h"
#include "worker/sim/excitation/csv_channels.h"
#include "worker/sim/metrics/metric.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator::identification {
namespace {

const Record* FindRecord(const IdentificationProblem& p, const std::string& name) {
  for (const Record& r : p.records) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::vector<std::string> RecordNames(const IdentificationProblem& p) {
  std::vector<std::string> names;
  for (const Record& r : p.records) names.push_back(r.name);
  return names;
}

std::vector<std::string> ColumnNames(const Record& r) {
  std::vector<std::string> names;
  for (const auto& [name, values] : r.columns) names.push_back(name);
  return names;
}

absl::Status ValidateRecord(const Record& r, const std::string& field) {
  if (r.name.empty()) return FieldError(field + ".name", "empty");
  if (r.time.size() < 16) {
    return FieldError(field + ".time", absl::StrCat("needs at least 16 samples (got ",
                                                    r.time.size(), ")"));
  }
  const double dt = (r.time.back() - r.time.front()) / static_cast<double>(r.time.size() - 1);
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const std::string at = absl::StrCat(field, ".time[", i, "]");
    if (!std::isfinite(r.time[i])) return FieldError(at, "not finite");
    if (i > 0 && !(r.time[i] > r.time[i - 1])) {
      return FieldError(at, "not after the previous sample (time must increase)");
    }
  }
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const std::string at = absl::StrCat(field, ".time[", i, "]");
    if (std::abs(r.time[i] - r.time.front() - static_cast<double>(i) * dt) > 1e-2 * dt) {
      return FieldError(at, "the time base is not uniform (resample the record)");
    }
  }
  for (const auto& [name, values] : r.columns) {
    const std::string cf = absl::StrCat(field, ".columns.", name);
    if (values.size() != r.time.size()) {
      return FieldError(cf, absl::StrCat("has ", values.size(), " samples but time has ",
                                         r.time.size()));
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) return FieldError(absl::StrCat(cf, "[", i, "]"), "not finite");
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateSegment(const IdentificationProblem& p, const Segment& s,
                             const std::string& field) {
  const Record* r = FindRecord(p, s.record);
  if (r == nullptr) {
    return FieldError(field + ".record",
                      text::UnknownNameMessage("record", s.record, RecordNames(p)));
  }
  const double length = r->time.back() - r->time.front();
  const double end = s.t_end > 0.0 ? s.t_end : length;
  if (!std::isfinite(s.t_start) || s.t_start < 0.0) {
    return FieldError(field + ".t_start", "must be finite and >= 0");
  }
  if (!std::isfinite(end) || end <= s.t_start || end > length * (1.0 + 1e-9)) {
    return FieldError(field + ".t_end", absl::StrCat("must lie in (t_start, ", length,
                                                     "] s of record '", s.record, "'"));
  }
  const double dt = length / static_cast<double>(r->time.size() - 1);
  if ((end - s.t_start) / dt < 16) return FieldError(field, "shorter than 16 samples");
  return absl::OkStatus();
}

absl::Status ValidateMaps(const IdentificationProblem& p, const std::vector<ChannelMap>& maps,
                          const std::string& field, const sim::CompiledModel& model, bool output) {
  std::set<std::string> used;
  for (int pass = 0; pass < 2; ++pass) {
    const Record* r = FindRecord(p, pass == 0 ? p.fit.record : p.validation.record);
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const ChannelMap& m = maps[i];
      const std::string mf = absl::StrCat(field, "[", i, "]");
      if (r != nullptr && r->columns.count(m.column) == 0) {
        return FieldError(mf + ".column",
                          absl::StrCat("unknown column '", m.column, "' of record '", r->name, "' ",
                                       text::KnownNamesHint(m.column, ColumnNames(*r))));
      }
      const bool known = output ? model.OutputIndex(m.target) >= 0 : model.InputIndex(m.target) >= 0;
      if (!known) {
        return FieldError(
            mf + ".target",
            absl::StrCat("unknown ", output ? "output '" : "input channel '", m.target,
                         "' of model ", model.name(), " ",
                         text::KnownNamesHint(m.target, output ? model.OutputNames()
                                                               : model.info().input_channels)));
      }
      if (!std::isfinite(m.scale) || m.scale == 0.0) {
        return FieldError(mf + ".scale", "must be finite and non-zero");
      }
      if (!std::isfinite(m.offset)) return FieldError(mf + ".offset", "must be finite");
      if (!std::isfinite(m.weight) || m.weight <= 0.0) {
        return FieldError(mf + ".weight", "must be finite and > 0");
      }
      if (pass == 0 && !used.insert(m.target).second) {
        return FieldError(mf + ".target", absl::StrCat("'", m.target, "' mapped twice"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateProblem(const IdentificationProblem& p) {
  if (p.records.empty()) return FieldError("records", "at least one record is needed");
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.records.size(); ++i) {
    const std::string field = absl::StrCat("records[", i, "]");
    SPRUNG_RETURN_IF_ERROR(ValidateRecord(p.records[i], field));
    if (!names.insert(p.records[i].name).second) {
      return FieldError(field + ".name", absl::StrCat("duplicate record '", p.records[i].name, "'"));
    }
  }
  SPRUNG_RETURN_IF_ERROR(ValidateSegment(p, p.fit, "fit"));
  SPRUNG_RETURN_IF_ERROR(ValidateSegment(p, p.validation, "validation"));
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::CompiledModel> model,
                          sim::CompiledModel::Compile(p.model));
  if (!model->dynamic()) return FieldError("model.topology", "identification needs a dynamic model");
  if (p.outputs.empty()) return FieldError("outputs", "at least one output must be mapped");
  if (p.inputs.empty()) return FieldError("inputs", "at least one input channel must be mapped");
  SPRUNG_RETURN_IF_ERROR(ValidateMaps(p, p.inputs, "inputs", *model, false));
  SPRUNG_RETURN_IF_ERROR(ValidateMaps(p, p.outputs, "outputs", *model, true));

  if (p.parameters.empty()) return FieldError("parameters", "at least one parameter to identify");
  std::set<std::string> model_parameters;
  for (const sim::ParameterInfo& info : model->parameters()) model_parameters.insert(info.name);
  // What a target may name: the model's parameters, then the engine's own.
  std::vector<std::string> known_targets = model->ParameterNames();
  known_targets.push_back(kOutputDelayTarget);
  known_targets.push_back(kInputLagTarget);
  std::set<std::string> parameter_names;
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const FitParameter& fp = p.parameters[i];
    const std::string field = absl::StrCat("parameters[", i, "]");
    if (fp.name.empty()) return FieldError(field + ".name", "empty");
    if (!parameter_names.insert(fp.name).second) {
      return FieldError(field + ".name", absl::StrCat("duplicate parameter '", fp.name, "'"));
    }
    if (!std::isfinite(fp.lower) || !std::isfinite(fp.upper)) {
      return FieldError(field, "bounds must be finite");
    }
    if (fp.lower > fp.upper) {
      return FieldError(field + ".lower", absl::StrCat("lower ", fp.lower, " > upper ", fp.upper));
    }
    if (std::isfinite(fp.initial) && (fp.initial < fp.lower || fp.initial > fp.upper)) {
      return FieldError(field + ".initial", absl::StrCat(fp.initial, " is outside [", fp.lower,
                                                         ", ", fp.upper, "]"));
    }
    const std::vector<std::string> targets =
        fp.targets.empty() ? std::vector<std::string>{fp.name} : fp.targets;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (!IsEngineTarget(targets[t]) && model_parameters.count(targets[t]) == 0) {
        return FieldError(absl::StrCat(field, ".targets[", t, "]"),
                          absl::StrCat("unknown parameter '", targets[t], "' of model ",
                                       model->name(), " ",
                                       text::KnownNamesHint(targets[t], known_targets)));
      }
    }
  }
  if (p.domain == FitDomain::kFrequency &&
      (!std::isfinite(p.f_low) || p.f_low < 0.0 || !std::isfinite(p.f_high) ||
       (p.f_high != 0.0 && p.f_high <= p.f_low))) {
    return FieldError("f_high", "the band needs 0 <= f_low < f_high (f_high 0: Nyquist)");
  }
  const std::vector<sim::ConnectionInfo>& connections = model->info().connections;
  const auto has_connection = [&](const std::string& name) {
    return std::any_of(connections.begin(), connections.end(),
                       [&](const sim::ConnectionInfo& c) { return c.name == name; });
  };
  for (std::size_t i = 0; i < p.sites.connections.size(); ++i) {
    if (!has_connection(p.sites.connections[i])) {
      return FieldError(absl::StrCat("sites.connections[", i, "]"),
                        absl::StrCat("unknown connection '", p.sites.connections[i],
                                     "' of model ", model->name(), " ",
                                     text::KnownNamesHint(p.sites.connections[i],
                                                          model->ConnectionNames())));
    }
  }
  if (!p.sites.scaled_connection.empty() && !has_connection(p.sites.scaled_connection)) {
    return FieldError("sites.scaled_connection",
                      text::UnknownNameMessage("connection", p.sites.scaled_connection,
                                               model->ConnectionNames()));
  }
  if (!p.sites.deflection_output.empty() && model->OutputIndex(p.sites.deflection_output) < 0) {
    return FieldError("sites.deflection_output",
                      text::UnknownNameMessage("output", p.sites.deflection_output,
                                               model->OutputNames()));
  }
  for (const auto& [field, output] :
       {std::pair<std::string, std::string>{"sites.force_output", p.sites.force_output},
        {"sites.command_output", p.sites.command_output}}) {
    if (!output.empty() && model->OutputIndex(output) < 0) {
      return FieldError(field, text::UnknownNameMessage("output", output, model->OutputNames()));
    }
  }
  if (!p.sites.damping_parameter.empty() && parameter_names.count(p.sites.damping_parameter) == 0) {
    // It names one of the identified parameters, not a model parameter.
    std::vector<std::string> identified;
    for (const FitParameter& fp : p.parameters) identified.push_back(fp.name);
    return FieldError("sites.damping_parameter",
                      text::UnknownNameMessage("parameter", p.sites.damping_parameter, identified));
  }
  if (!p.sites.lag_input.empty() &&
      std::none_of(p.inputs.begin(), p.inputs.end(),
                   [&](const ChannelMap& m) { return m.target == p.sites.lag_input; })) {
    return FieldError("sites.lag_input",
                      absl::StrCat("'", p.sites.lag_input, "' is not the target of any input"));
  }
  if (!std::isfinite(p.sites.friction_velocity) || p.sites.friction_velocity < 0.0) {
    return FieldError("sites.friction_velocity", "must be finite and >= 0");
  }
  if (!p.sites.connections.empty() && p.sites.deflection_output.empty()) {
    return FieldError("sites.deflection_output", "required when effects go into connections");
  }
  const std::vector<std::string> known = EffectNames();
  for (std::size_t i = 0; i < p.sites.effects.size(); ++i) {
    if (std::find(known.begin(), known.end(), p.sites.effects[i]) == known.end()) {
      return FieldError(absl::StrCat("sites.effects[", i, "]"),
                        text::UnknownNameMessage("effect", p.sites.effects[i], known));
    }
  }
  std::set<std::string> limit_names;
  for (std::size_t i = 0; i < p.constraints.size(); ++i) {
    const OutputLimit& c = p.constraints[i];
    const std::string f = absl::StrCat("constraints[", i, "]");
    if (model->OutputIndex(c.metric.output) < 0) {
      return FieldError(f + ".metric.output",
                        absl::StrCat("unknown output '", c.metric.output, "' of model ",
                                     p.model.topology, " ",
                                     text::KnownNamesHint(c.metric.output, model->OutputNames())));
    }
    const Record* fit = nullptr;
    for (const Record& r : p.records) {
      if (r.name == p.fit.record) fit = &r;
    }
    if (fit != nullptr && fit->time.size() >= 2) {
      const double duration = fit->time.back() - fit->time.front();
      SPRUNG_RETURN_IF_ERROR(sim::ValidateMetric(
          c.metric, static_cast<double>(fit->time.size() - 1) / duration, duration, f + ".metric"));
    }
    if (!std::isfinite(c.bound)) return FieldError(f + ".bound", "must be finite");
    if (!std::isfinite(c.weight) || c.weight <= 0.0) return FieldError(f + ".weight", "must be > 0");
    if (!limit_names.insert(LimitName(c)).second) {
      return FieldError(f + ".name", absl::StrCat("'", LimitName(c), "' repeated"));
    }
  }
  const FitBudget& b = p.budget;
  if (b.islands < 1 || b.island_size < 2 || b.generations < 0 || b.lm_iterations < 1 ||
      b.screen_lm_iterations < 1 || b.max_effects < 0 || b.batch_size < 1 || b.max_refits < 1 ||
      !(b.min_explained >= 0.0 && b.min_explained < 1.0) || b.start_generations < 0) {
    return FieldError("budget", "islands >= 1, island_size >= 2, generations >= 0, "
                                "lm_iterations >= 1, screen_lm_iterations >= 1, "
                                "max_effects >= 0, batch_size >= 1, max_refits >= 1, "
                                "0 <= min_explained < 1, start_generations >= 0");
  }
  if (!(std::isfinite(b.max_step) && b.max_step >= 0.0)) {
    return FieldError("budget.max_step",
                      absl::StrFormat("must be >= 0 and finite, s (got %g)", b.max_step));
  }
  const Acceptance& a = p.acceptance;
  const auto check = [](const char* field, double value, bool ok, const char* rule) {
    return ok ? absl::OkStatus()
              : FieldError(absl::StrCat("acceptance.", field),
                           absl::StrFormat("must be %s (got %g)", rule, value));
  };
  SPRUNG_RETURN_IF_ERROR(check("min_validation_gain", a.min_validation_gain,
                               a.min_validation_gain >= 0.0 && a.min_validation_gain < 1.0,
                               "in [0, 1)"));
  SPRUNG_RETURN_IF_ERROR(check("min_bic_drop", a.min_bic_drop,
                               a.min_bic_drop >= 0.0 && std::isfinite(a.min_bic_drop), ">= 0"));
  SPRUNG_RETURN_IF_ERROR(
      check("min_z", a.min_z, a.min_z >= 0.0 && std::isfinite(a.min_z), ">= 0"));
  SPRUNG_RETURN_IF_ERROR(check("max_base_move", a.max_base_move,
                               a.max_base_move > 0.0 && std::isfinite(a.max_base_move), "> 0"));
  SPRUNG_RETURN_IF_ERROR(check("structure_ratio", a.structure_ratio,
                               a.structure_ratio >= 1.0 && std::isfinite(a.structure_ratio),
                               ">= 1"));
  return absl::OkStatus();
}

std::string LimitName(const OutputLimit& limit) {
  return limit.name.empty() ? absl::StrCat(limit.metric.output, " ", limit.metric.kind)
                            : limit.name;
}

absl::StatusOr<Record> ParseRecordCsv(const std::string& text, const std::string& name,
                                      const std::string& time_column,
                                      const std::vector<std::string>& columns,
                                      double resample_hz, const std::string& source) {
  // Spreadsheet exports quote header names and end every line with a comma; drop both so the
  // strict channel reader sees plain CSV.
  std::string clean;
  clean.reserve(text.size());
  bool header = true;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line.back() == ',') line.pop_back();
    if (header && !line.empty()) {
      line.erase(std::remove(line.begin(), line.end(), '"'), line.end());
      header = false;
    }
    clean += line;
    clean += '\n';
    start = end + 1;
  }
  sim::CsvChannelsOptions options;
  options.time_column = time_column;
  options.channels = columns;
  options.sample_rate = resample_hz;
  options.anti_alias = true;
  SPRUNG_ASSIGN_OR_RETURN(sim::ChannelsTable table, sim::ParseChannelsCsv(clean, options, source));
  Record record;
  record.name = name;
  record.time = std::move(table.time);
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    record.columns[table.names[c]] = std::move(table.values[c]);
  }
  return record;
}

}  // namespace sprung::coordinator::identification
