// PreparedCache: the worker's cache of prepared requests, keyed by request content.
//
// A study sends the same model, scenarios, metrics and series with every batch; only the
// candidates change. sim::Prepare (validation, model compilation and above all ISO 8608 road
// synthesis) costs about a third of one quarter-car evaluation, so preparing once per content
// instead of once per batch removes that cost from every batch after the first
// (docs/performance.md). The key is the request's deterministic wire encoding without the
// candidates, compared in full (the hash table hashes it; a hash collision can never hand out
// the wrong plan). A PreparedRequest is immutable, so one cached plan serves any number of
// concurrent batches and results are bit-identical to preparing afresh.
//
// Bounded: at most max_entries plans and at most max_bytes of estimated cost (the caller's
// estimate of the plan's memory); the least recently used plans are evicted first. A plan
// that is still in use by a batch stays alive through its shared_ptr after eviction.
//
// Thread-safe. Concurrent misses on one key prepare once: the other callers wait for that
// result. Failed preparations are returned to every waiter but never kept.
#ifndef SPRUNG_WORKER_SERVICE_PREPARED_CACHE_H_
#define SPRUNG_WORKER_SERVICE_PREPARED_CACHE_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <string>

#include "absl/base/thread_annotations.h"
#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "sprung/v1/simulator.pb.h"
#include "worker/sim/evaluate.h"

namespace sprung::worker {

using SharedPrepared = std::shared_ptr<const sim::PreparedRequest>;

struct PreparedCacheOptions {
  std::size_t max_entries = 16;
  std::size_t max_bytes = std::size_t{256} << 20;
};

struct PreparedCacheStats {
  std::int64_t hits = 0;
  std::int64_t misses = 0;     // preparations started
  std::int64_t evictions = 0;
  std::size_t entries = 0;
  std::size_t bytes = 0;       // estimated cost of the kept entries
};

class PreparedCache {
 public:
  explicit PreparedCache(PreparedCacheOptions options = {});

  PreparedCache(const PreparedCache&) = delete;
  PreparedCache& operator=(const PreparedCache&) = delete;

  // The plan for `key`, calling prepare() (outside the lock) on a miss. `cost` is the entry's
  // estimated memory; an entry costing more than max_bytes is prepared but not kept.
  absl::StatusOr<SharedPrepared> GetOrPrepare(
      const std::string& key, std::size_t cost,
      const std::function<absl::StatusOr<SharedPrepared>()>& prepare)
      ABSL_LOCKS_EXCLUDED(mu_);

  PreparedCacheStats Stats() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  using Result = absl::StatusOr<SharedPrepared>;
  struct Entry {
    std::shared_future<Result> result;
    std::size_t cost = 0;
    std::list<std::string>::iterator lru;  // position in lru_ (front: most recent)
    bool ready = false;  // false while the preparing thread works; never evicted then
  };

  void EvictOverBudget() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const PreparedCacheOptions options_;
  mutable absl::Mutex mu_;
  absl::flat_hash_map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
  std::list<std::string> lru_ ABSL_GUARDED_BY(mu_);
  PreparedCacheStats stats_ ABSL_GUARDED_BY(mu_);
};

// The cache key of a request: the deterministic wire encoding of its model, scenarios, metrics
// and series (everything sim::Prepare reads), without the candidates.
std::string PreparedCacheKey(const v1::EvaluateRequest& request);

// The worker's use of the cache: the plan for `request` (PrepareRequest under `limits` on a
// miss), keyed by PreparedCacheKey and costed by EstimatePreparedBytes.
absl::StatusOr<SharedPrepared> GetOrPrepareRequest(PreparedCache& cache,
                                                   const v1::EvaluateRequest& request,
                                                   const sim::Limits& limits);

// Estimated memory of a prepared request: its converted inputs (about the size of the key) and
// one synthesised road per input channel and scenario (RandomRoad keeps height and slope on a
// grid of 8 points per 0.35 m wavelength over at least 909 m: about 0.5 MiB per channel for
// roads up to about 20 km).
std::size_t EstimatePreparedBytes(const v1::EvaluateRequest& request, std::size_t key_bytes);

}  // namespace sprung::worker

#endif  // SPRUNG_WORKER_SERVICE_PREPARED_CACHE_H_
