#include "coordinator/identification/io/spec_proto.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "worker/service/convert.h"

namespace sprung::coordinator::identification {
namespace {

ChannelMap Map(const v1::ChannelMapping& m) {
  return {m.column(), m.target(), m.scale() == 0.0 ? 1.0 : m.scale(), m.offset(),
          m.weight() == 0.0 ? 1.0 : m.weight()};
}

Segment Window(const v1::RecordWindow& w) { return {w.record(), w.t_start(), w.t_end()}; }

absl::StatusOr<Record> LoadRecord(const v1::MeasuredRecord& r, const std::set<std::string>& columns,
                                  const std::string& base_dir, const std::string& field) {
  Record record;
  if (!r.csv().empty()) {
    if (r.time_size() > 0 || r.columns_size() > 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ": give either csv or inline time/columns, not both"));
    }
    const std::string path =
        r.csv().front() == '/' || base_dir.empty() ? r.csv() : absl::StrCat(base_dir, "/", r.csv());
    std::ifstream in(path, std::ios::binary);
    if (!in) return absl::NotFoundError(absl::StrCat(field, ".csv: cannot open ", path));
    std::ostringstream text;
    text << in.rdbuf();
    if (!std::isfinite(r.resample_hz()) || r.resample_hz() < 0) {
      return absl::InvalidArgumentError(absl::StrCat(field, ".resample_hz: must be >= 0"));
    }
    SPRUNG_ASSIGN_OR_RETURN(record, ParseRecordCsv(text.str(), r.name(), r.time_column(),
                                                   {columns.begin(), columns.end()},
                                                   r.resample_hz(), path));
  } else {
    record.name = r.name();
    record.time.assign(r.time().begin(), r.time().end());
    for (const auto& [name, column] : r.columns()) {
      record.columns[name].assign(column.values().begin(), column.values().end());
    }
  }
  if (r.t_max() < 0 || !std::isfinite(r.t_max())) {
    return absl::InvalidArgumentError(absl::StrCat(field, ".t_max: must be >= 0"));
  }
  if (r.t_max() > 0 && !record.time.empty()) {
    std::size_t n = 0;
    while (n < record.time.size() && record.time[n] <= record.time.front() + r.t_max()) ++n;
    record.time.resize(n);
    for (auto& [name, values] : record.columns) {
      if (values.size() > n) values.resize(n);
    }
  }
  return record;
}

// The record columns the mappings read (a CSV record loads only these).
std::set<std::string> MappedColumns(const v1::IdentificationSpec& spec) {
  std::set<std::string> columns;
  for (const v1::ChannelMapping& m : spec.inputs()) columns.insert(m.column());
  for (const v1::ChannelMapping& m : spec.outputs()) columns.insert(m.column());
  return columns;
}

}  // namespace

absl::StatusOr<v1::IdentificationSpec> InlineRecords(const v1::IdentificationSpec& spec,
                                                     const std::string& base_dir) {
  v1::IdentificationSpec out = spec;
  const std::set<std::string> columns = MappedColumns(spec);
  for (int i = 0; i < spec.records_size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(Record r, LoadRecord(spec.records(i), columns, base_dir,
                                                 absl::StrCat("records[", i, "]")));
    v1::MeasuredRecord& inlined = *out.mutable_records(i);
    inlined.Clear();
    inlined.set_name(spec.records(i).name());
    inlined.mutable_time()->Assign(r.time.begin(), r.time.end());
    for (const auto& [name, values] : r.columns) {
      (*inlined.mutable_columns())[name].mutable_values()->Assign(values.begin(), values.end());
    }
  }
  return out;
}

absl::StatusOr<IdentificationProblem> ProblemFromSpec(const v1::IdentificationSpec& spec,
                                                      const std::string& base_dir) {
  IdentificationProblem p;
  p.name = spec.name();
  p.model = worker::ToSim(spec.model());
  for (const v1::ChannelMapping& m : spec.inputs()) p.inputs.push_back(Map(m));
  for (const v1::ChannelMapping& m : spec.outputs()) p.outputs.push_back(Map(m));
  const std::set<std::string> columns = MappedColumns(spec);
  for (int i = 0; i < spec.records_size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(Record r, LoadRecord(spec.records(i), columns, base_dir,
                                                 absl::StrCat("records[", i, "]")));
    p.records.push_back(std::move(r));
  }
  for (const v1::IdentifiedParameter& fp : spec.parameters()) {
    p.parameters.push_back({fp.name(),
                            {fp.targets().begin(), fp.targets().end()},
                            fp.lower(),
                            fp.upper(),
                            fp.has_initial() ? fp.initial() : std::nan("")});
  }
  p.fit = Window(spec.fit());
  p.validation = Window(spec.validation());
  if (spec.domain().empty() || spec.domain() == "time") {
    p.domain = FitDomain::kTime;
  } else if (spec.domain() == "frequency") {
    p.domain = FitDomain::kFrequency;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("domain: unknown '", spec.domain(), "' (time or frequency)"));
  }
  p.f_low = spec.f_low();
  p.f_high = spec.f_high();
  const v1::EffectSites& s = spec.sites();
  p.sites.connections.assign(s.connections().begin(), s.connections().end());
  p.sites.scaled_connection = s.scaled_connection();
  p.sites.deflection_output = s.deflection_output();
  p.sites.force_output = s.force_output();
  p.sites.command_output = s.command_output();
  p.sites.friction_velocity = s.friction_velocity();
  p.sites.damping_parameter = s.damping_parameter();
  p.sites.lag_input = s.lag_input();
  p.sites.effects.assign(s.effects().begin(), s.effects().end());
  for (const v1::OutputLimit& c : spec.constraints()) {
    p.constraints.push_back({c.name(), worker::ToSim(c.metric()), c.at_least(), c.bound(),
                             c.weight() == 0.0 ? 10.0 : c.weight()});
  }
  const v1::IdentificationBudget& b = spec.budget();
  if (b.islands() != 0) p.budget.islands = b.islands();
  if (b.island_size() != 0) p.budget.island_size = b.island_size();
  if (b.has_generations()) p.budget.generations = b.generations();
  if (b.lm_iterations() != 0) p.budget.lm_iterations = b.lm_iterations();
  if (b.screen_lm_iterations() != 0) p.budget.screen_lm_iterations = b.screen_lm_iterations();
  if (b.has_max_effects()) p.budget.max_effects = b.max_effects();
  if (b.seed() != 0) p.budget.seed = b.seed();
  if (b.batch_size() != 0) p.budget.batch_size = b.batch_size();
  if (b.max_refits() != 0) p.budget.max_refits = b.max_refits();
  if (b.has_min_explained()) p.budget.min_explained = b.min_explained();
  if (b.has_start_generations()) p.budget.start_generations = b.start_generations();
  p.budget.max_step = b.max_step();
  if (spec.acceptance().has_min_validation_gain()) {
    p.acceptance.min_validation_gain = spec.acceptance().min_validation_gain();
  }
  if (spec.acceptance().has_min_bic_drop()) p.acceptance.min_bic_drop = spec.acceptance().min_bic_drop();
  if (spec.acceptance().has_min_z()) p.acceptance.min_z = spec.acceptance().min_z();
  if (spec.acceptance().has_max_base_move()) {
    p.acceptance.max_base_move = spec.acceptance().max_base_move();
  }
  if (spec.acceptance().has_structure_ratio()) {
    p.acceptance.structure_ratio = spec.acceptance().structure_ratio();
  }
  return p;
}

}  // namespace sprung::coordinator::identification
