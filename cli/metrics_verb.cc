// sprung metrics: ISO 2631-1 and spectral figures of measured records, offline. Engineers bring
// seat-acceleration logs as CSV (a time column and channels) and want a_w, MTVV, VDV, the crest
// factor, PSD bands and the total value a_v, computed exactly as the workers compute them.
#include <cmath>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "cli/verbs.h"
#include "nlohmann/json.hpp"
#include "worker/sim/excitation/csv_channels.h"
#include "worker/sim/metrics/iso2631.h"
#include "worker/sim/metrics/metric.h"

namespace sprung::cli {
namespace {

struct MetricsFlags {
  std::string file;
  std::string time;
  std::vector<std::string> columns;
  std::string weighting = "wk";
  double rate = 0.0;
  std::vector<std::string> bands;  // "LO:HI" in Hz
  double t_start = 0.0;
  double t_end = 0.0;
  std::string total;               // "x,y,z" columns for a_v
  std::string factors = "health";  // total_value factors
  bool json = false;
};

// The record's sampling rate: the resampling rate when given, else the file's own, which must
// then be uniform (every step within 1 % of the mean) for spectra and filters to mean anything.
absl::StatusOr<double> SampleRate(const sim::ChannelsTable& table, double requested) {
  if (requested > 0) return requested;
  const size_t n = table.time.size();
  if (n < 2) return absl::InvalidArgumentError("time: fewer than two samples");
  const double mean_dt = (table.time.back() - table.time.front()) / static_cast<double>(n - 1);
  for (size_t k = 1; k < n; ++k) {
    const double dt = table.time[k] - table.time[k - 1];
    if (std::fabs(dt - mean_dt) > 0.01 * mean_dt) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "time: not uniformly sampled (step %g s at t = %g s, mean %g s); give --rate HZ to "
          "resample",
          dt, table.time[k], mean_dt));
    }
  }
  return 1.0 / mean_dt;
}

sim::MetricSpec Spec(const std::string& kind, const MetricsFlags& f, const std::string& output) {
  sim::MetricSpec m;
  m.kind = kind;
  m.output = output;
  m.t_start = f.t_start;
  m.t_end = f.t_end;
  return m;
}

int RunMetrics(MetricsFlags f) {
  // The flag is checked as itself, before the file is read, and then written the one way the
  // metric specs and the output use.
  absl::StatusOr<sim::Weighting> weighting = sim::ParseWeighting(f.weighting);
  if (!weighting.ok()) {
    return Fail("metrics",
                absl::InvalidArgumentError(absl::StrCat("--weighting: ", std::string(weighting.status().message()))),
                kExitUsage);
  }
  f.weighting = std::string(sim::WeightingName(*weighting));
  sim::CsvChannelsOptions options;
  options.time_column = f.time;
  options.channels = f.columns;
  options.sample_rate = f.rate;
  absl::StatusOr<sim::ChannelsTable> table = sim::LoadChannelsCsv(f.file, options);
  if (!table.ok()) {
    return Fail("metrics", table.status(),
                absl::IsNotFound(table.status()) ? kExitFailure : kExitUsage);
  }
  absl::StatusOr<double> rate = SampleRate(*table, f.rate);
  if (!rate.ok()) return Fail("metrics", rate.status(), kExitUsage);
  const double duration = static_cast<double>(table->time.size()) / *rate;

  // Every metric of every column, validated before any is computed.
  struct Item {
    std::string column;
    std::string key;
    sim::MetricSpec spec;
  };
  std::vector<Item> items;
  const bool weighted = f.weighting != "none";
  for (const std::string& column : table->names) {
    for (const char* kind : {"rms", "max_abs", "peak_to_peak"}) {
      items.push_back({column, kind, Spec(kind, f, column)});
    }
    if (weighted) {
      for (const char* kind : {"weighted_rms", "mtvv", "vdv", "crest_factor"}) {
        Item item{column, kind, Spec(kind, f, column)};
        item.spec.weighting = f.weighting;
        items.push_back(item);
      }
    }
    for (const std::string& band : f.bands) {
      const std::vector<std::string> edges = absl::StrSplit(band, ':');
      Item item{column, "psd_band_" + band, Spec("psd_band", f, column)};
      if (edges.size() != 2 || !absl::SimpleAtod(edges[0], &item.spec.f_low) ||
          !absl::SimpleAtod(edges[1], &item.spec.f_high)) {
        return Fail("metrics", absl::InvalidArgumentError(absl::StrCat(
                                   "--band '", band, "': expected LOW_HZ:HIGH_HZ")),
                    kExitUsage);
      }
      items.push_back(item);
    }
  }
  if (!f.total.empty()) {
    Item item{"", "total_value", Spec("total_value", f, f.total)};
    item.spec.weighting = f.factors;
    items.push_back(item);
  }
  for (const Item& item : items) {
    const std::string field = item.column.empty() ? "--total" : "--column " + item.column;
    if (absl::Status s = sim::ValidateMetric(item.spec, *rate, duration, field); !s.ok()) {
      return Fail("metrics", s, kExitUsage);
    }
  }

  nlohmann::json columns = nlohmann::json::object();
  nlohmann::json out = {{"file", f.file},
                        {"sample_rate", *rate},
                        {"samples", table->time.size()},
                        {"weighting", f.weighting}};
  for (const Item& item : items) {
    std::vector<std::span<const double>> records;
    for (const std::string& name : sim::MetricOutputs(item.spec)) {
      size_t c = 0;
      while (c < table->names.size() && table->names[c] != name) ++c;
      if (c == table->names.size()) {
        return Fail("metrics",
                    absl::InvalidArgumentError(absl::StrCat("--total: no column '", name, "'")),
                    kExitUsage);
      }
      records.emplace_back(table->values[c]);
    }
    absl::StatusOr<double> value = sim::ComputeMetric(item.spec, records, *rate);
    if (!value.ok()) return Fail("metrics", value.status(), kExitFailure);
    if (item.column.empty()) {
      out["total_value"] = {{"columns", f.total}, {"factors", f.factors}, {"value", *value},
                            {"comfort", sim::ComfortLabels(*value)}};
    } else {
      columns[item.column][item.key] = *value;
      if (item.key == "weighted_rms") {
        columns[item.column]["comfort"] = sim::ComfortLabels(*value);
      }
    }
  }
  out["columns"] = columns;
  if (f.json) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << absl::StrFormat("%s: %d samples at %g Hz, weighting %s\n", f.file,
                               table->time.size(), *rate, f.weighting);
  for (const auto& [column, values] : columns.items()) {
    std::cout << column << "\n";
    for (const auto& [key, value] : values.items()) {
      if (value.is_number()) {
        std::cout << absl::StrFormat("  %-22s %.6g\n", key, value.get<double>());
      } else {
        std::cout << absl::StrFormat("  %-22s %s\n", key, value.dump());
      }
    }
  }
  if (out.contains("total_value")) {
    std::cout << absl::StrFormat("total value a_v (%s)  %.6g  %s\n", f.factors,
                                 out["total_value"]["value"].get<double>(),
                                 out["total_value"]["comfort"].dump());
  }
  return kExitOk;
}

}  // namespace

Verb AddMetricsVerb(CLI::App& app) {
  auto f = std::make_shared<MetricsFlags>();
  CLI::App* cmd = app.add_subcommand(
      "metrics", "ISO 2631-1 and PSD figures of a measured CSV record (offline)");
  cmd->add_option("file", f->file, "CSV: a time column (s) and channels")->required();
  cmd->add_option("--time", f->time, "time column (default: the first column)");
  cmd->add_option("--column", f->columns, "channel to analyse (repeatable; default: all)");
  cmd->add_option("--weighting", f->weighting, absl::StrCat(absl::StrJoin(sim::KnownWeightingNames(), ", "), ", any case (default Wk)"));
  cmd->add_option("--rate", f->rate, "resample to this rate in Hz (default: the file's own)");
  cmd->add_option("--band", f->bands, "PSD band LOW:HIGH in Hz (repeatable)");
  cmd->add_option("--t-start", f->t_start, "window start in s (default 0)");
  cmd->add_option("--t-end", f->t_end, "window end in s (default: the end)");
  cmd->add_option("--total", f->total, "x,y,z columns for the total value a_v");
  cmd->add_option("--factors", f->factors, "a_v factors: health (1.4,1.4,1), comfort or kx,ky,kz");
  cmd->add_flag("--json", f->json, "machine-readable output");
  return {cmd, [f] { return RunMetrics(*f); }};
}

}  // namespace sprung::cli
