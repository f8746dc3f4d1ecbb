#include "coordinator/identification/io/virtual_iteration_spec.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "coordinator/identification/problem.h"
#include "worker/service/convert.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator::identification {
namespace {

// The column names of a CSV header (what ParseRecordCsv accepts: quotes and one trailing comma
// dropped, fields trimmed), so a mapping to a missing column can be named by its field.
std::vector<std::string> HeaderNames(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  line.erase(std::remove(line.begin(), line.end(), '"'), line.end());
  std::vector<std::string> names;
  for (absl::string_view name : absl::StrSplit(line, ',')) {
    names.emplace_back(absl::StripAsciiWhitespace(name));
  }
  if (names.size() > 1 && names.back().empty()) names.pop_back();
  return names;
}

// The record with only `columns` kept; CSV through ParseRecordCsv (the identify loader's rules),
// inline arrays as given. Uniformity is checked by the caller.
absl::StatusOr<Record> LoadRecord(const v1::MeasuredRecord& r, const std::vector<std::string>& columns,
                                  const std::vector<std::string>& column_fields,
                                  const std::string& base_dir) {
  if (!std::isfinite(r.resample_hz()) || r.resample_hz() < 0) {
    return FieldError("record.resample_hz", "must be >= 0");
  }
  if (!std::isfinite(r.t_max()) || r.t_max() < 0) return FieldError("record.t_max", "must be >= 0");
  Record record;
  if (!r.csv().empty()) {
    if (r.time_size() > 0 || r.columns_size() > 0) {
      return FieldError("record", "give either csv or inline time/columns, not both");
    }
    const std::string path =
        r.csv().front() == '/' || base_dir.empty() ? r.csv() : absl::StrCat(base_dir, "/", r.csv());
    std::ifstream in(path, std::ios::binary);
    if (!in) return absl::NotFoundError(absl::StrCat("record.csv: cannot open ", path));
    std::ostringstream text;
    text << in.rdbuf();
    const std::vector<std::string> header = HeaderNames(text.str());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (std::find(header.begin(), header.end(), columns[c]) == header.end()) {
        return FieldError(column_fields[c],
                          absl::StrCat("unknown column '", columns[c], "' of ", path, " ",
                                       text::KnownNamesHint(columns[c], header)));
      }
    }
    absl::StatusOr<Record> parsed =
        ParseRecordCsv(text.str(), r.name(), r.time_column(), columns, r.resample_hz(), path);
    if (!parsed.ok()) return FieldError("record.csv", std::string(parsed.status().message()));
    record = *std::move(parsed);
  } else {
    if (r.resample_hz() > 0) return FieldError("record.resample_hz", "only for csv records");
    record.time.assign(r.time().begin(), r.time().end());
    for (const std::string& c : columns) {
      const auto it = r.columns().find(c);
      if (it == r.columns().end()) continue;  // reported against the mapping by the caller
      record.columns[c].assign(it->second.values().begin(), it->second.values().end());
      if (record.columns[c].size() != record.time.size()) {
        return FieldError(absl::StrCat("record.columns.", c),
                          absl::StrCat("has ", record.columns[c].size(), " samples but time has ",
                                       record.time.size()));
      }
    }
  }
  if (r.t_max() > 0 && !record.time.empty()) {
    std::size_t n = 0;
    while (n < record.time.size() && record.time[n] <= record.time.front() + r.t_max()) ++n;
    record.time.resize(n);
    for (auto& [name, values] : record.columns) values.resize(n);
  }
  return record;
}

// The sample rate of a uniform time base (the identify rule: every sample within 1 % of an
// interval of its place on the grid).
absl::StatusOr<double> UniformRate(const std::vector<double>& time) {
  if (time.size() < 2) return FieldError("record.time", "needs at least two samples");
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1]))) {
      return FieldError(absl::StrCat("record.time[", i, "]"), "must be finite and increasing");
    }
    if (std::abs(time[i] - time.front() - static_cast<double>(i) * dt) > 1e-2 * dt) {
      return FieldError(absl::StrCat("record.time[", i, "]"),
                        "the time base is not uniform (set record.resample_hz)");
    }
  }
  return 1.0 / dt;
}

}  // namespace

absl::StatusOr<VirtualIterationSetup> VirtualIterationFromSpec(const v1::VirtualIterationSpec& spec,
                                                               const std::string& base_dir) {
  VirtualIterationSetup setup;
  setup.name = spec.name();
  VirtualIterationProblem& p = setup.problem;
  p.model = worker::ToSim(spec.model());
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::CompiledModel> model,
                          sim::CompiledModel::Compile(p.model));
  if (!model->dynamic()) return FieldError("model.topology", "virtual iteration needs a dynamic model");

  if (spec.inputs().empty()) return FieldError("inputs", "at least one model input channel");
  for (int i = 0; i < spec.inputs_size(); ++i) {
    const std::string& channel = spec.inputs(i);
    const std::string field = absl::StrCat("inputs[", i, "]");
    if (model->InputIndex(channel) < 0) {
      return FieldError(field, absl::StrCat("unknown input channel '", channel, "' of model ",
                                            model->name(), " ",
                                            text::KnownNamesHint(channel,
                                                                 model->info().input_channels)));
    }
    if (std::find(p.inputs.begin(), p.inputs.end(), channel) != p.inputs.end()) {
      return FieldError(field, absl::StrCat("'", channel, "' listed twice"));
    }
    p.inputs.push_back(channel);
  }

  if (spec.outputs().empty()) return FieldError("outputs", "at least one measured output");
  std::vector<std::string> columns, column_fields;
  for (int i = 0; i < spec.outputs_size(); ++i) {
    const v1::ChannelMapping& m = spec.outputs(i);
    const std::string field = absl::StrCat("outputs[", i, "]");
    if (model->OutputIndex(m.target()) < 0) {
      return FieldError(field + ".target",
                        absl::StrCat("unknown output '", m.target(), "' of model ", model->name(),
                                     " ", text::KnownNamesHint(m.target(), model->OutputNames())));
    }
    if (std::find(p.outputs.begin(), p.outputs.end(), m.target()) != p.outputs.end()) {
      return FieldError(field + ".target", absl::StrCat("'", m.target(), "' mapped twice"));
    }
    if (!std::isfinite(m.scale()) || !std::isfinite(m.offset())) {
      return FieldError(field, "scale and offset must be finite");
    }
    if (m.weight() != 0.0) return FieldError(field + ".weight", "not used by virtual iteration");
    if (m.column().empty()) return FieldError(field + ".column", "empty");
    p.outputs.push_back(m.target());
    if (std::find(columns.begin(), columns.end(), m.column()) == columns.end()) {
      columns.push_back(m.column());
      column_fields.push_back(field + ".column");
    }
  }

  SPRUNG_ASSIGN_OR_RETURN(Record record, LoadRecord(spec.record(), columns, column_fields, base_dir));
  SPRUNG_ASSIGN_OR_RETURN(p.sample_rate, UniformRate(record.time));
  setup.t_start = record.time.front();
  for (int i = 0; i < spec.outputs_size(); ++i) {
    const v1::ChannelMapping& m = spec.outputs(i);
    const auto it = record.columns.find(m.column());
    if (it == record.columns.end()) {
      // An inline record (a CSV's columns were checked against its header): its own columns,
      // sorted, as the protobuf map has no order.
      std::vector<std::string> known;
      for (const auto& [name, column] : spec.record().columns()) known.push_back(name);
      std::sort(known.begin(), known.end());
      return FieldError(absl::StrCat("outputs[", i, "].column"),
                        absl::StrCat("unknown column '", m.column(), "' of the record ",
                                     text::KnownNamesHint(m.column(), known)));
    }
    const double scale = m.scale() == 0.0 ? 1.0 : m.scale();
    std::vector<double> target(it->second.size());
    for (std::size_t k = 0; k < target.size(); ++k) {
      target[k] = scale * it->second[k] + m.offset();
      if (!std::isfinite(target[k])) {
        return FieldError(absl::StrCat("record.columns.", m.column(), "[", k, "]"), "not finite");
      }
    }
    p.targets.push_back(std::move(target));
  }

  // Options: 0 means the default of VirtualIterationProblem.
  const VirtualIterationProblem defaults;
  if (spec.iterations() < 0) return FieldError("iterations", "must be >= 0");
  p.iterations = spec.iterations() == 0 ? defaults.iterations : spec.iterations();
  // A real option: finite and >= 0, 0 taking the default.
  const auto option = [](double value, double fallback, const char* field,
                         double* out) -> absl::Status {
    if (!std::isfinite(value) || value < 0.0) {
      return FieldError(field, "must be finite and >= 0 (0: the default)");
    }
    *out = value == 0.0 ? fallback : value;
    return absl::OkStatus();
  };
  SPRUNG_RETURN_IF_ERROR(option(spec.gain(), defaults.gain, "gain", &p.gain));
  SPRUNG_RETURN_IF_ERROR(option(spec.noise_rms(), defaults.noise_rms, "noise_rms", &p.noise_rms));
  SPRUNG_RETURN_IF_ERROR(
      option(spec.regularisation(), defaults.regularisation, "regularisation", &p.regularisation));
  SPRUNG_RETURN_IF_ERROR(option(spec.f_low(), defaults.f_low, "f_low", &p.f_low));
  const double nyquist = p.sample_rate / 2;
  if (!std::isfinite(spec.f_high()) || spec.f_high() < 0 || spec.f_high() > nyquist * (1 + 1e-9)) {
    return FieldError("f_high", absl::StrCat("must lie in [0, ", nyquist, "] Hz (0: Nyquist)"));
  }
  p.f_high = spec.f_high();
  if ((p.f_high > 0 ? p.f_high : nyquist) <= p.f_low) {
    return FieldError("f_low", absl::StrCat("the band needs f_low < f_high (f_low ", p.f_low,
                                            " Hz, f_high ", p.f_high > 0 ? p.f_high : nyquist,
                                            " Hz)"));
  }
  const int n = static_cast<int>(record.time.size());
  if (spec.segment() != 0 && spec.segment() < 16) return FieldError("segment", "must be >= 16");
  p.segment = spec.segment() == 0 ? defaults.segment : spec.segment();
  if (2 * p.segment > n) {
    return FieldError("segment", absl::StrCat("the record's ", n, " samples hold fewer than two ",
                                              p.segment, "-sample FRF segments"));
  }
  p.seed = spec.seed() == 0 ? defaults.seed : spec.seed();
  return setup;
}

}  // namespace sprung::coordinator::identification
