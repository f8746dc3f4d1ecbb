#include "worker/service/prepared_cache.h"

#include <atomic>
#include <thread>
#include <vector>

#include "absl/synchronization/notification.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"
#include "gtest/gtest.h"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"

namespace sprung::worker {
namespace {

// A stand-in plan for the bookkeeping tests: which preparation produced it.
class TaggedPlan : public sim::PreparedRequest {
 public:
  explicit TaggedPlan(int tag) : tag_(tag) {}
  sim::CandidateResult Evaluate(const sim::Candidate&) const override { return {}; }
  int tag() const { return tag_; }

 private:
  int tag_;
};

int Tag(const absl::StatusOr<SharedPrepared>& p) {
  return dynamic_cast<const TaggedPlan&>(**p).tag();
}

// Prepares a TaggedPlan numbered by how many preparations ran before it.
struct CountingPreparer {
  std::atomic<int> calls{0};
  std::function<absl::StatusOr<SharedPrepared>()> Fn() {
    return [this]() -> absl::StatusOr<SharedPrepared> {
      return SharedPrepared(std::make_shared<TaggedPlan>(calls++));
    };
  }
};

v1::EvaluateRequest RoadRequest(double ks_of_candidate, double speed = 20.0) {
  v1::EvaluateRequest request;
  request.mutable_model()->set_topology("quarter_car");
  (*request.mutable_model()->mutable_parameters())["ms"] = 400.0;
  (*request.mutable_model()->mutable_parameters())["mu"] = 45.0;
  v1::Scenario* road = request.add_scenarios();
  road->set_name("road");
  road->set_duration(2.0);
  road->set_sample_rate(200.0);
  road->set_speed(speed);
  road->mutable_excitation()->set_type("iso8608");
  road->mutable_excitation()->set_road_class("C");
  v1::Metric* rms = request.add_metrics();
  rms->set_output("body_acc");
  rms->set_kind("rms");
  v1::Candidate* c = request.add_candidates();
  c->set_id("c");
  (*c->mutable_parameters())["ks"] = ks_of_candidate;
  return request;
}

TEST(PreparedCacheKey, IgnoresCandidatesAndMapOrderButNotContent) {
  const std::string key = PreparedCacheKey(RoadRequest(20000.0));
  EXPECT_EQ(PreparedCacheKey(RoadRequest(30000.0)), key);
  // The same parameters inserted in the other order encode identically.
  v1::EvaluateRequest reordered = RoadRequest(20000.0);
  reordered.mutable_model()->clear_parameters();
  (*reordered.mutable_model()->mutable_parameters())["mu"] = 45.0;
  (*reordered.mutable_model()->mutable_parameters())["ms"] = 400.0;
  EXPECT_EQ(PreparedCacheKey(reordered), key);
  EXPECT_NE(PreparedCacheKey(RoadRequest(20000.0, 25.0)), key);
  // Without candidates the key is exactly the request's own deterministic wire encoding.
  v1::EvaluateRequest bare = RoadRequest(20000.0);
  bare.clear_candidates();
  std::string wire;
  {
    google::protobuf::io::StringOutputStream stream(&wire);
    google::protobuf::io::CodedOutputStream out(&stream);
    out.SetSerializationDeterministic(true);
    ASSERT_TRUE(bare.SerializeToCodedStream(&out));
  }
  EXPECT_EQ(key, wire);
}

TEST(PreparedCache, HitReturnsTheSamePlanAndMissPreparesAnother) {
  PreparedCache cache;
  CountingPreparer preparer;
  auto a1 = cache.GetOrPrepare("a", 10, preparer.Fn());
  auto a2 = cache.GetOrPrepare("a", 10, preparer.Fn());
  auto b = cache.GetOrPrepare("b", 10, preparer.Fn());
  ASSERT_TRUE(a1.ok() && a2.ok() && b.ok());
  EXPECT_EQ(a1->get(), a2->get());
  EXPECT_EQ(Tag(a1), 0);
  EXPECT_EQ(Tag(b), 1);
  EXPECT_EQ(preparer.calls.load(), 2);
  const PreparedCacheStats stats = cache.Stats();
  EXPECT_EQ(stats.hits, 1);
  EXPECT_EQ(stats.misses, 2);
  EXPECT_EQ(stats.entries, 2u);
  EXPECT_EQ(stats.bytes, 20u);
}

TEST(PreparedCache, EvictsTheLeastRecentlyUsedBeyondMaxEntries) {
  PreparedCache cache({.max_entries = 2, .max_bytes = 1000});
  CountingPreparer preparer;
  ASSERT_TRUE(cache.GetOrPrepare("a", 1, preparer.Fn()).ok());  // plan 0
  ASSERT_TRUE(cache.GetOrPrepare("b", 1, preparer.Fn()).ok());  // plan 1
  ASSERT_TRUE(cache.GetOrPrepare("a", 1, preparer.Fn()).ok());  // hit: b is now oldest
  ASSERT_TRUE(cache.GetOrPrepare("c", 1, preparer.Fn()).ok());  // plan 2 evicts b
  EXPECT_EQ(Tag(cache.GetOrPrepare("a", 1, preparer.Fn())), 0);
  EXPECT_EQ(Tag(cache.GetOrPrepare("b", 1, preparer.Fn())), 3);  // prepared again
  EXPECT_EQ(cache.Stats().evictions, 2);                         // b, then c
  EXPECT_EQ(cache.Stats().entries, 2u);
}

TEST(PreparedCache, EvictsBeyondMaxBytesAndNeverKeepsAnOversizedPlan) {
  PreparedCache cache({.max_entries = 10, .max_bytes = 100});
  CountingPreparer preparer;
  ASSERT_TRUE(cache.GetOrPrepare("a", 60, preparer.Fn()).ok());
  ASSERT_TRUE(cache.GetOrPrepare("b", 60, preparer.Fn()).ok());  // 120 > 100: a goes
  EXPECT_EQ(cache.Stats().entries, 1u);
  EXPECT_EQ(cache.Stats().bytes, 60u);
  auto huge = cache.GetOrPrepare("huge", 101, preparer.Fn());
  ASSERT_TRUE(huge.ok());  // served, not kept, and b survives
  EXPECT_EQ(cache.Stats().entries, 1u);
  EXPECT_EQ(Tag(cache.GetOrPrepare("b", 60, preparer.Fn())), 1);
  EXPECT_EQ(preparer.calls.load(), 3);
}

TEST(PreparedCache, ZeroEntriesPreparesEveryTime) {
  PreparedCache cache({.max_entries = 0});
  CountingPreparer preparer;
  EXPECT_EQ(Tag(cache.GetOrPrepare("a", 1, preparer.Fn())), 0);
  EXPECT_EQ(Tag(cache.GetOrPrepare("a", 1, preparer.Fn())), 1);
  EXPECT_EQ(cache.Stats().entries, 0u);
}

TEST(PreparedCache, FailuresAndExceptionsReachTheCallerAndAreNotKept) {
  PreparedCache cache;
  int calls = 0;
  auto failing = [&calls]() -> absl::StatusOr<SharedPrepared> {
    ++calls;
    return absl::InvalidArgumentError("scenarios[0].duration: must be positive");
  };
  EXPECT_EQ(cache.GetOrPrepare("bad", 1, failing).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(cache.GetOrPrepare("bad", 1, failing).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(calls, 2);
  auto throwing = []() -> absl::StatusOr<SharedPrepared> { throw std::bad_alloc(); };
  EXPECT_EQ(cache.GetOrPrepare("throws", 1, throwing).status().code(),
            absl::StatusCode::kInternal);
  EXPECT_EQ(cache.Stats().entries, 0u);
}

TEST(PreparedCache, ConcurrentMissesOnOneKeyPrepareOnceAndShareThePlan) {
  PreparedCache cache;
  std::atomic<int> calls{0};
  absl::Notification release;
  // The first preparation blocks until every thread has asked, so they all meet it in flight.
  auto slow = [&]() -> absl::StatusOr<SharedPrepared> {
    ++calls;
    release.WaitForNotification();
    return SharedPrepared(std::make_shared<TaggedPlan>(7));
  };
  constexpr int kThreads = 8;
  std::vector<const sim::PreparedRequest*> seen(kThreads);
  std::atomic<int> asked{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ++asked;
      auto p = cache.GetOrPrepare("k", 1, slow);
      seen[t] = p.ok() ? p->get() : nullptr;
    });
  }
  while (asked.load() < kThreads || cache.Stats().hits + cache.Stats().misses < kThreads) {
    std::this_thread::yield();
  }
  release.Notify();
  for (auto& t : threads) t.join();
  EXPECT_EQ(calls.load(), 1);
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_NE(seen[t], nullptr);
    EXPECT_EQ(seen[t], seen[0]);
  }
}

TEST(PreparedCache, ConcurrentUseOfARealPlanGivesBitIdenticalResults) {
  const v1::EvaluateRequest request = RoadRequest(21000.0);
  absl::StatusOr<v1::EvaluateResponse> fresh = EvaluateInProcess(request);
  ASSERT_TRUE(fresh.ok()) << fresh.status();
  const double expected = fresh->evaluations(0).metrics().at("road/body_acc/rms");

  PreparedCache cache({.max_entries = 1});
  constexpr int kThreads = 4;
  std::vector<double> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto p = GetOrPrepareRequest(cache, request, {});
      got[t] = p.ok() ? EvaluateCandidate(**p, request.candidates(0)).metrics().at(
                            "road/body_acc/rms")
                      : -1.0;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_GT(expected, 0.0);
  for (double g : got) EXPECT_EQ(g, expected);  // exact: the same plan, the same arithmetic
  EXPECT_EQ(cache.Stats().misses, 1);
}

}  // namespace
}  // namespace sprung::worker
