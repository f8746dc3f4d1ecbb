#include "worker/service/prepared_cache.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"
#include "worker/service/in_process.h"

namespace sprung::worker {

PreparedCache::PreparedCache(PreparedCacheOptions options) : options_(options) {}

absl::StatusOr<SharedPrepared> PreparedCache::GetOrPrepare(
    const std::string& key, std::size_t cost,
    const std::function<absl::StatusOr<SharedPrepared>()>& prepare) {
  std::promise<Result> promise;
  std::shared_future<Result> cached;
  {
    absl::MutexLock lock(&mu_);
    auto it = entries_.find(key);
    if (it != entries_.end()) {
      ++stats_.hits;
      lru_.splice(lru_.begin(), lru_, it->second.lru);
      cached = it->second.result;
    } else {
      ++stats_.misses;
      lru_.push_front(key);
      Entry& entry = entries_[key];
      entry.result = promise.get_future().share();
      entry.lru = lru_.begin();
    }
  }
  // A hit may be on a key another thread is still preparing: wait for it, unlocked.
  if (cached.valid()) return cached.get();

  Result result = absl::InternalError("preparing the request raised an exception");
  try {
    result = prepare();
  } catch (const std::exception& e) {
    result = absl::InternalError(absl::StrCat("preparing the request: ", e.what()));
  }
  promise.set_value(result);

  absl::MutexLock lock(&mu_);
  auto it = entries_.find(key);  // still there: entries that are not ready are never evicted
  if (!result.ok() || cost > options_.max_bytes) {
    lru_.erase(it->second.lru);
    entries_.erase(it);
    return result;
  }
  it->second.ready = true;
  it->second.cost = cost;
  stats_.bytes += cost;
  EvictOverBudget();
  return result;
}

void PreparedCache::EvictOverBudget() {
  auto over = [this] {
    return entries_.size() > options_.max_entries || stats_.bytes > options_.max_bytes;
  };
  // From the least recently used end; entries still being prepared are skipped.
  for (auto pos = lru_.end(); over() && pos != lru_.begin();) {
    --pos;
    auto it = entries_.find(*pos);
    if (!it->second.ready) continue;
    stats_.bytes -= it->second.cost;
    ++stats_.evictions;
    entries_.erase(it);
    pos = lru_.erase(pos);
  }
}

PreparedCacheStats PreparedCache::Stats() const {
  absl::MutexLock lock(&mu_);
  PreparedCacheStats stats = stats_;
  stats.entries = entries_.size();
  return stats;
}

std::string PreparedCacheKey(const v1::EvaluateRequest& request) {
  std::string key;
  {
    google::protobuf::io::StringOutputStream stream(&key);
    google::protobuf::io::CodedOutputStream out(&stream);
    // Deterministic: map fields (parameters, channels) in key order, so equal content gives
    // equal bytes whatever order the sender filled the maps in.
    out.SetSerializationDeterministic(true);
    // Field numbers of EvaluateRequest, each part length-delimited (wire type 2): the same
    // bytes as the request's own encoding without its candidates.
    auto write = [&out](int field, const google::protobuf::MessageLite& message) {
      out.WriteTag(static_cast<std::uint32_t>(field << 3 | 2));
      out.WriteVarint64(message.ByteSizeLong());
      message.SerializeWithCachedSizes(&out);
    };
    write(1, request.model());
    for (const v1::Scenario& s : request.scenarios()) write(2, s);
    for (const v1::Metric& m : request.metrics()) write(3, m);
    for (const v1::SeriesRequest& s : request.series()) write(4, s);
  }
  return key;
}

absl::StatusOr<SharedPrepared> GetOrPrepareRequest(PreparedCache& cache,
                                                   const v1::EvaluateRequest& request,
                                                   const sim::Limits& limits) {
  const std::string key = PreparedCacheKey(request);
  return cache.GetOrPrepare(key, EstimatePreparedBytes(request, key.size()),
                            [&]() -> absl::StatusOr<SharedPrepared> {
                              SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::PreparedRequest> fresh,
                                                      PrepareRequest(request, limits));
                              return SharedPrepared(std::move(fresh));
                            });
}

std::size_t EstimatePreparedBytes(const v1::EvaluateRequest& request, std::size_t key_bytes) {
  // Per road: height and slope (16 bytes) on a power-of-two grid of spacing 1 / (8 * 2.83) m
  // covering max(speed * duration, 909 m); counted for up to four channels per scenario.
  constexpr double kGridSpacing = 1.0 / (8.0 * 2.83);
  constexpr double kMinLength = 909.0;
  constexpr int kChannels = 4;
  double bytes = 2.0 * static_cast<double>(key_bytes);
  for (const v1::Scenario& s : request.scenarios()) {
    const double length = std::max(kMinLength, s.speed() * s.duration());
    if (!std::isfinite(length)) continue;  // refused by Prepare anyway
    const double points = std::exp2(std::ceil(std::log2(std::max(1.0, length / kGridSpacing))));
    bytes += kChannels * 16.0 * std::min(points, std::exp2(22));
  }
  return static_cast<std::size_t>(bytes);
}

}  // namespace sprung::worker
