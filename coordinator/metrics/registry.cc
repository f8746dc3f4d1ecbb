#include "coordinator/metrics/registry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::metrics {

namespace {

bool ValidName(const std::string& name, bool allow_colon) {
  if (name.empty()) return false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
                       (allow_colon && c == ':');
    const bool digit = c >= '0' && c <= '9';
    if (!(alpha || (i > 0 && digit))) return false;
  }
  return true;
}

Labels Sorted(Labels labels) {
  std::sort(labels.begin(), labels.end());
  return labels;
}

void CheckLabels(const Labels& labels, MetricType type) {
  for (const auto& [k, v] : labels) {
    SPRUNG_CHECK(ValidName(k, false));
    SPRUNG_CHECK(k.rfind("__", 0) != 0);
    SPRUNG_CHECK(!(type == MetricType::kHistogram && k == "le"));
  }
}

const char* TypeName(MetricType type) {
  switch (type) {
    case MetricType::kCounter:
      return "counter";
    case MetricType::kGauge:
      return "gauge";
    case MetricType::kHistogram:
      return "histogram";
  }
  return "untyped";
}

std::string EscapeHelp(const std::string& help) {
  std::string out;
  for (char c : help) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

void AppendSample(std::string* out, const std::string& name, const Labels& labels,
                  double value) {
  absl::StrAppend(out, name, FormatLabels(labels), " ", FormatValue(value), "\n");
}

}  // namespace

std::string FormatValue(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  char buf[32];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);  // counts: "10", never "1e+01"
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", value);
  // Shortest text that reads back as the same double, so "0.1" stays "0.1".
  for (int precision = 1; precision <= 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buf;
}

std::string FormatLabels(const Labels& labels) {
  if (labels.empty()) return "";
  std::string out = "{";
  for (size_t i = 0; i < labels.size(); ++i) {
    if (i > 0) out += ",";
    absl::StrAppend(&out, labels[i].first, "=\"");
    for (char c : labels[i].second) {
      if (c == '\\') {
        out += "\\\\";
      } else if (c == '"') {
        out += "\\\"";
      } else if (c == '\n') {
        out += "\\n";
      } else {
        out += c;
      }
    }
    out += "\"";
  }
  return out + "}";
}

Registry::Family& Registry::FamilyFor(const std::string& name, const std::string& help,
                                      MetricType type, const Labels& labels) {
  SPRUNG_CHECK(ValidName(name, true));
  CheckLabels(labels, type);
  auto [it, inserted] = families_.try_emplace(name);
  Family& f = it->second;
  if (inserted) {
    f.help = help;
    f.type = type;
  }
  SPRUNG_CHECK(f.type == type);
  SPRUNG_CHECK(!f.collect);  // a callback family has no series objects
  return f;
}

Counter* Registry::AddCounter(const std::string& name, const std::string& help, Labels labels) {
  labels = Sorted(std::move(labels));
  absl::MutexLock lock(&mu_);
  auto& slot = FamilyFor(name, help, MetricType::kCounter, labels).counters[labels];
  if (slot == nullptr) slot = std::make_unique<Counter>();
  return slot.get();
}

Gauge* Registry::AddGauge(const std::string& name, const std::string& help, Labels labels) {
  labels = Sorted(std::move(labels));
  absl::MutexLock lock(&mu_);
  auto& slot = FamilyFor(name, help, MetricType::kGauge, labels).gauges[labels];
  if (slot == nullptr) slot = std::make_unique<Gauge>();
  return slot.get();
}

Histogram* Registry::AddHistogram(const std::string& name, const std::string& help,
                                  const std::vector<double>& upper_bounds, Labels labels) {
  SPRUNG_CHECK(ValidBucketBounds(upper_bounds));
  labels = Sorted(std::move(labels));
  absl::MutexLock lock(&mu_);
  Family& f = FamilyFor(name, help, MetricType::kHistogram, labels);
  if (f.bounds.empty()) f.bounds = upper_bounds;
  SPRUNG_CHECK(f.bounds == upper_bounds);
  auto& slot = f.histograms[labels];
  if (slot == nullptr) slot = std::make_unique<Histogram>(upper_bounds);
  return slot.get();
}

void Registry::AddCallback(const std::string& name, const std::string& help, MetricType type,
                           std::function<std::vector<Sample>()> collect) {
  SPRUNG_CHECK(ValidName(name, true));
  SPRUNG_CHECK(type != MetricType::kHistogram);
  SPRUNG_CHECK(collect != nullptr);
  absl::MutexLock lock(&mu_);
  auto [it, inserted] = families_.try_emplace(name);
  SPRUNG_CHECK(inserted);
  it->second.help = help;
  it->second.type = type;
  it->second.collect = std::move(collect);
}

std::string Registry::Exposition() const {
  // Copy what the scrape needs under the lock, then read values and run callbacks without it
  // (a callback may take its own locks, e.g. the dispatcher's).
  struct View {
    std::string name;
    std::string help;
    MetricType type;
    std::vector<std::pair<Labels, const Counter*>> counters;
    std::vector<std::pair<Labels, const Gauge*>> gauges;
    std::vector<std::pair<Labels, const Histogram*>> histograms;
    std::function<std::vector<Sample>()> collect;
  };
  std::vector<View> views;
  {
    absl::MutexLock lock(&mu_);
    for (const auto& [name, f] : families_) {
      View v{name, f.help, f.type, {}, {}, {}, f.collect};
      for (const auto& [l, c] : f.counters) v.counters.emplace_back(l, c.get());
      for (const auto& [l, g] : f.gauges) v.gauges.emplace_back(l, g.get());
      for (const auto& [l, h] : f.histograms) v.histograms.emplace_back(l, h.get());
      views.push_back(std::move(v));
    }
  }
  std::string out;
  for (const View& v : views) {
    absl::StrAppend(&out, "# HELP ", v.name, " ", EscapeHelp(v.help), "\n# TYPE ", v.name, " ",
                    TypeName(v.type), "\n");
    for (const auto& [l, c] : v.counters) AppendSample(&out, v.name, l, c->Value());
    for (const auto& [l, g] : v.gauges) AppendSample(&out, v.name, l, g->Value());
    for (const auto& [l, h] : v.histograms) {
      const Histogram::Snapshot s = h->Read();
      for (size_t i = 0; i <= s.upper_bounds.size(); ++i) {
        Labels with_le = l;
        with_le.emplace_back("le", i < s.upper_bounds.size() ? FormatValue(s.upper_bounds[i])
                                                             : std::string("+Inf"));
        AppendSample(&out, v.name + "_bucket", with_le, static_cast<double>(s.cumulative[i]));
      }
      AppendSample(&out, v.name + "_sum", l, s.sum);
      AppendSample(&out, v.name + "_count", l, static_cast<double>(s.count));
    }
    if (v.collect) {
      for (Sample& s : v.collect()) AppendSample(&out, v.name, Sorted(std::move(s.labels)), s.value);
    }
  }
  return out;
}

}  // namespace sprung::metrics
