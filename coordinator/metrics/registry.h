// Registry: the named metric families of a process and their Prometheus text exposition
// (format 0.0.4, what /metrics serves).
//
//   metrics::Registry registry;
//   metrics::Counter* done = registry.AddCounter("sprung_evaluations_total",
//                                                "Evaluations stored", {{"status", "ok"}});
//   done->Increment();
//   registry.AddCallback("sprung_studies", "Studies by state", MetricType::kGauge,
//                        [&] { return StudiesByState(); });   // computed at scrape time
//   std::string text = registry.Exposition();
//
// A family is one name with one help text and type; each distinct label set is one series.
// Asking again for the same name and labels returns the same object, so independent callers
// may share a series. Registering a name twice with different types or buckets is a
// programmer error (aborts). Metric objects live as long as the registry.
//
// Thread-safe. Callbacks run during Exposition() on the scraping thread, outside the
// registry's lock; they must not call back into the registry.
#ifndef SPRUNG_COORDINATOR_METRICS_REGISTRY_H_
#define SPRUNG_COORDINATOR_METRICS_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "coordinator/metrics/metrics.h"

namespace sprung::metrics {

// Label name -> value pairs; order does not matter (they are sorted by name).
using Labels = std::vector<std::pair<std::string, std::string>>;

enum class MetricType { kCounter, kGauge, kHistogram };

// One sample a callback reports: its labels and value.
struct Sample {
  Labels labels;
  double value = 0.0;
};

class Registry {
 public:
  // REQUIRES: `name` matches [a-zA-Z_:][a-zA-Z0-9_:]*, label names [a-zA-Z_][a-zA-Z0-9_]*
  // and do not start with "__" (reserved); `le` is reserved for histograms.
  Counter* AddCounter(const std::string& name, const std::string& help, Labels labels = {});
  Gauge* AddGauge(const std::string& name, const std::string& help, Labels labels = {});
  Histogram* AddHistogram(const std::string& name, const std::string& help,
                          const std::vector<double>& upper_bounds, Labels labels = {});
  // A counter or gauge family whose samples `collect` computes at scrape time (from state
  // another component owns: studies by state, the dispatcher's queue).
  void AddCallback(const std::string& name, const std::string& help, MetricType type,
                   std::function<std::vector<Sample>()> collect);

  // Every family in name order, "# HELP", "# TYPE" then its samples.
  std::string Exposition() const;

 private:
  struct Family {
    std::string help;
    MetricType type = MetricType::kCounter;
    std::vector<double> bounds;  // histograms
    std::map<Labels, std::unique_ptr<Counter>> counters;
    std::map<Labels, std::unique_ptr<Gauge>> gauges;
    std::map<Labels, std::unique_ptr<Histogram>> histograms;
    std::function<std::vector<Sample>()> collect;
  };
  Family& FamilyFor(const std::string& name, const std::string& help, MetricType type,
                    const Labels& labels) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  mutable absl::Mutex mu_;
  std::map<std::string, Family> families_ ABSL_GUARDED_BY(mu_);
};

// "1", "0.25", "1e-05", "+Inf", "NaN": a sample value as the exposition format spells it.
std::string FormatValue(double value);

// `{a="x",b="y"}` with \\, \" and \n escaped; "" for no labels.
std::string FormatLabels(const Labels& labels);

}  // namespace sprung::metrics

#endif  // SPRUNG_COORDINATOR_METRICS_REGISTRY_H_
