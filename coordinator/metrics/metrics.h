// Counter, Gauge and Histogram: the three metric kinds of the Prometheus data model, each one
// time series (one name and one set of label values). They are created by and owned by a
// Registry (coordinator/metrics/registry.h), which hands out stable pointers.
//
// Thread-safe and lock-free on the hot path: updates are atomic operations, so dispatch and
// storage code may record from any thread without contending with a scrape.
#ifndef SPRUNG_COORDINATOR_METRICS_METRICS_H_
#define SPRUNG_COORDINATOR_METRICS_METRICS_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace sprung::metrics {

// A value that only goes up (events, seconds spent). Resets only when the process restarts.
class Counter {
 public:
  // REQUIRES: by >= 0 (a counter never decreases).
  void Increment(double by = 1.0);
  double Value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> value_{0.0};
};

// A value that goes up and down (queue depth, connections open).
class Gauge {
 public:
  void Set(double value) { value_.store(value, std::memory_order_relaxed); }
  void Add(double by);
  double Value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> value_{0.0};
};

// Observations counted into fixed buckets by upper bound, plus their sum and count.
class Histogram {
 public:
  // `upper_bounds` strictly increasing and finite; the +Inf bucket is implicit.
  // REQUIRES: a valid bound list (ValidBucketBounds).
  explicit Histogram(std::vector<double> upper_bounds);

  void Observe(double value);

  struct Snapshot {
    std::vector<double> upper_bounds;        // without +Inf
    std::vector<uint64_t> cumulative;        // per bound, then +Inf (== count); size bounds+1
    double sum = 0.0;
    uint64_t count = 0;
  };
  // Cumulative counts as the exposition format wants them. Concurrent observations may be
  // half-included, never double-counted.
  Snapshot Read() const;

 private:
  const std::vector<double> upper_bounds_;
  std::unique_ptr<std::atomic<uint64_t>[]> buckets_;  // non-cumulative, size bounds+1
  std::atomic<double> sum_{0.0};
};

// True when `bounds` is non-empty, finite and strictly increasing.
bool ValidBucketBounds(const std::vector<double>& bounds);

// Bounds start, start*factor, ... (count of them), for latencies spanning decades.
// REQUIRES: start > 0, factor > 1, count >= 1.
std::vector<double> ExponentialBuckets(double start, double factor, int count);

}  // namespace sprung::metrics

#endif  // SPRUNG_COORDINATOR_METRICS_METRICS_H_
