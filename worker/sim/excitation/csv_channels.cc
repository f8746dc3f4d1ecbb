#include "worker/sim/excitation/csv_channels.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::sim {
namespace {

// Splits at every `sep` (this Abseil's StrSplit wants absl::string_view, not std's).
std::vector<std::string_view> Split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = s.find(sep, start);
    out.push_back(s.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

std::string_view Trim(std::string_view s) {
  const auto not_space = [](char c) { return c != ' ' && c != '\t' && c != '\r'; };
  while (!s.empty() && !not_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && !not_space(s.back())) s.remove_suffix(1);
  return s;
}

// The whole field as a finite double.
bool ParseFinite(std::string_view field, double* out) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);  // from_chars rejects '+'
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), *out);
  return ec == std::errc() && end == field.data() + field.size() && std::isfinite(*out);
}

// y(t) of the piecewise-linear interpolant, and its running integral from time[0], with the
// segment i such that time[i] <= t <= time[i + 1]. REQUIRES: time[0] <= t <= time.back().
struct Linear {
  const std::vector<double>& time;
  const std::vector<double>& y;
  std::vector<double> integral;  // at each sample

  Linear(const std::vector<double>& t, const std::vector<double>& v) : time(t), y(v) {
    integral.assign(t.size(), 0.0);
    for (std::size_t i = 1; i < t.size(); ++i) {
      integral[i] = integral[i - 1] + 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
    }
  }
  std::size_t Segment(double t) const {
    const auto it = std::upper_bound(time.begin(), time.end(), t);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - time.begin() - 1, 0));
    return std::min(i, time.size() - 2);
  }
  double Value(double t) const {
    const std::size_t i = Segment(t);
    const double a = (t - time[i]) / (time[i + 1] - time[i]);
    return y[i] + a * (y[i + 1] - y[i]);
  }
  double Integral(double t) const {
    const std::size_t i = Segment(t);
    return integral[i] + 0.5 * (t - time[i]) * (y[i] + Value(t));
  }
};

absl::Status Resample(const CsvChannelsOptions& options, std::string_view source,
                      ChannelsTable* table) {
  const double fs = options.sample_rate;
  const std::vector<double> in_time = table->time;
  const double t0 = in_time.front(), t1 = in_time.back();
  // Bounded before the count becomes an integer: 1e300 s at 1 Hz neither fits a size_t nor
  // memory (found by fuzz/csv, docs/reliability.md).
  const double count = std::floor((t1 - t0) * fs * (1.0 + 1e-12)) + 1.0;
  if (!(count <= kMaxResampledSamples)) {
    return absl::InvalidArgumentError(absl::StrCat(
        std::string(source), ": sample_rate: ", fs, " Hz over the record's ", t1 - t0,
        " s gives ", count, " samples, above the limit of ", kMaxResampledSamples));
  }
  const auto n = static_cast<std::size_t>(count);
  const double mean_rate = static_cast<double>(in_time.size() - 1) / (t1 - t0);
  const bool average = options.anti_alias && fs < mean_rate;
  std::vector<double> out_time(n);
  for (std::size_t k = 0; k < n; ++k) {
    out_time[k] = std::min(t1, t0 + static_cast<double>(k) / fs);
  }
  for (std::vector<double>& values : table->values) {
    const Linear line(in_time, values);
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = out_time[k];
      const double w = std::min({0.5 / fs, t - t0, t1 - t});
      out[k] = average && w > 0.0 ? (line.Integral(t + w) - line.Integral(t - w)) / (2.0 * w)
                                  : line.Value(t);
    }
    values = std::move(out);
  }
  table->time = std::move(out_time);
  if (table->time.size() < 2) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(source), ": sample_rate: ", fs,
                                                   " Hz leaves fewer than 2 "
                                                   "samples over the record's ",
                                                   t1 - t0, " s"));
  }
  return absl::OkStatus();
}

}  // namespace

ExcitationSpec ChannelsTable::Series(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  SPRUNG_CHECK(it != names.end());
  ExcitationSpec spec;
  spec.type = "series";
  spec.time = time;
  spec.values = values[static_cast<std::size_t>(it - names.begin())];
  return spec;
}

absl::StatusOr<ChannelsTable> ParseChannelsCsv(std::string_view text,
                                               const CsvChannelsOptions& options,
                                               std::string_view source_view) {
  const std::string source(source_view);
  const auto at = [&](std::size_t line) { return absl::StrCat(source, ":", line, ": "); };
  if (!std::isfinite(options.sample_rate) || options.sample_rate < 0.0) {
    return absl::InvalidArgumentError(absl::StrCat(source,
                                                   ": sample_rate: must be finite and "
                                                   ">= 0 (got ",
                                                   options.sample_rate, ")"));
  }
  const std::vector<std::string_view> lines = Split(text, '\n');
  std::vector<std::string> header;
  std::size_t time_col = 0;
  std::vector<std::size_t> cols;  // the requested channels' column indices
  ChannelsTable table;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::size_t line = li + 1;
    if (Trim(lines[li]).empty()) continue;
    std::vector<std::string_view> fields = Split(lines[li], ',');
    for (std::string_view& f : fields) f = Trim(f);
    if (header.empty()) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string name(fields[c]);
        if (name.empty()) {
          return absl::InvalidArgumentError(
              absl::StrCat(at(line), "column ", c + 1, " has an empty name"));
        }
        if (std::find(header.begin(), header.end(), name) != header.end()) {
          return absl::InvalidArgumentError(
              absl::StrCat(at(line), "duplicate column name '", name, "'"));
        }
        header.push_back(name);
      }
      const auto find = [&](const std::string& name) {
        return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                        header.begin());
      };
      if (!options.time_column.empty()) {
        time_col = find(options.time_column);
        if (time_col == header.size()) {
          return absl::InvalidArgumentError(
              absl::StrCat(source, ": time_column: '", options.time_column,
                           "' is not in the header ",
                           text::KnownNamesHint(options.time_column, header)));
        }
      }
      if (options.channels.empty()) {
        for (std::size_t c = 0; c < header.size(); ++c) {
          if (c != time_col) cols.push_back(c);
        }
      } else {
        for (const std::string& name : options.channels) {
          const std::size_t c = find(name);
          if (c != header.size() && c == time_col) {
            return absl::InvalidArgumentError(absl::StrCat(
                source, ": channels: column '", name, "' is the time column, not a channel"));
          }
          if (c == header.size()) {
            std::vector<std::string> channels = header;
            if (time_col < header.size()) channels.erase(channels.begin() + time_col);
            return absl::InvalidArgumentError(
                absl::StrCat(source, ": channels: column '", name,
                             "' is not a channel of the header ",
                             text::KnownNamesHint(name, channels)));
          }
          cols.push_back(c);
        }
      }
      if (cols.empty()) {
        return absl::InvalidArgumentError(absl::StrCat(at(line), "no channel columns"));
      }
      for (std::size_t c : cols) table.names.push_back(header[c]);
      table.values.resize(cols.size());
      continue;
    }
    if (fields.size() != header.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(at(line), "has ", fields.size(), " fields, the header has ", header.size()));
    }
    const auto number = [&](std::size_t c, double* v) -> absl::Status {
      if (ParseFinite(fields[c], v)) return absl::OkStatus();
      return absl::InvalidArgumentError(absl::StrCat(at(line), "column '", header[c], "': '",
                                                     std::string(fields[c]),
                                                     "' is not a finite number"));
    };
    double t;
    SPRUNG_RETURN_IF_ERROR(number(time_col, &t));
    if (!table.time.empty() && !(t > table.time.back())) {
      return absl::InvalidArgumentError(absl::StrCat(at(line), "column '", header[time_col],
                                                     "': ", t, " is not after the previous time ",
                                                     table.time.back()));
    }
    table.time.push_back(t);
    for (std::size_t i = 0; i < cols.size(); ++i) {
      double v;
      SPRUNG_RETURN_IF_ERROR(number(cols[i], &v));
      table.values[i].push_back(v);
    }
  }
  if (header.empty()) return absl::InvalidArgumentError(absl::StrCat(source, ": no header line"));
  if (table.time.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": needs at least 2 data rows, has ", table.time.size()));
  }
  if (options.sample_rate > 0.0) SPRUNG_RETURN_IF_ERROR(Resample(options, source, &table));
  return table;
}

absl::StatusOr<ChannelsTable> LoadChannelsCsv(const std::string& path,
                                              const CsvChannelsOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::ostringstream text;
  text << in.rdbuf();
  return ParseChannelsCsv(text.str(), options, path);
}

}  // namespace sprung::sim
