#include "coordinator/metrics/registry.h"

#include <limits>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::metrics {
namespace {

using ::testing::HasSubstr;

TEST(Registry, SameNameAndLabelsReturnTheSameSeriesWhateverTheLabelOrder) {
  Registry r;
  Counter* a = r.AddCounter("x_total", "x", {{"a", "1"}, {"b", "2"}});
  Counter* b = r.AddCounter("x_total", "x", {{"b", "2"}, {"a", "1"}});
  Counter* c = r.AddCounter("x_total", "x", {{"a", "1"}, {"b", "3"}});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Registry, CountersFromManyThreadsLoseNoIncrement) {
  Registry r;
  Counter* c = r.AddCounter("hits_total", "hits");
  Histogram* h = r.AddHistogram("lat_seconds", "latency", {0.5, 1.0});
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 10000; ++i) {
        c->Increment();
        h->Observe(0.25);
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(c->Value(), 80000.0);
  EXPECT_EQ(h->Read().count, 80000u);
  EXPECT_DOUBLE_EQ(h->Read().sum, 20000.0);
}

TEST(Registry, HistogramBucketsAreCumulativeWithBoundsInclusive) {
  Registry r;
  Histogram* h = r.AddHistogram("d_seconds", "durations", {0.1, 1.0, 10.0}, {{"op", "commit"}});
  for (double v : {0.05, 0.1, 0.5, 1.0, 3.0, 100.0}) h->Observe(v);
  const std::string text = r.Exposition();
  EXPECT_THAT(text, HasSubstr("# TYPE d_seconds histogram\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_bucket{op=\"commit\",le=\"0.1\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_bucket{op=\"commit\",le=\"1\"} 4\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_bucket{op=\"commit\",le=\"10\"} 5\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_bucket{op=\"commit\",le=\"+Inf\"} 6\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_sum{op=\"commit\"} 104.65\n"));
  EXPECT_THAT(text, HasSubstr("d_seconds_count{op=\"commit\"} 6\n"));
}

TEST(Registry, ExpositionHasHelpTypeAndEscapedLabelValues) {
  Registry r;
  r.AddGauge("queue_depth", "Batches queued\nnow")->Set(3);
  r.AddCounter("events_total", "Events", {{"study", "a\"b\\c\nd"}})->Increment(2.5);
  const std::string text = r.Exposition();
  EXPECT_THAT(text, HasSubstr("# HELP queue_depth Batches queued\\nnow\n# TYPE queue_depth gauge\n"
                              "queue_depth 3\n"));
  EXPECT_THAT(text, HasSubstr("events_total{study=\"a\\\"b\\\\c\\nd\"} 2.5\n"));
}

TEST(Registry, CallbackFamiliesAreComputedAtEveryScrape) {
  Registry r;
  int scrapes = 0;
  r.AddCallback("studies", "Studies by state", MetricType::kGauge, [&] {
    ++scrapes;
    return std::vector<Sample>{{{{"state", "running"}}, static_cast<double>(scrapes)}};
  });
  EXPECT_THAT(r.Exposition(), HasSubstr("studies{state=\"running\"} 1\n"));
  EXPECT_THAT(r.Exposition(), HasSubstr("studies{state=\"running\"} 2\n"));
}

TEST(FormatValue, PrintsTheShortestTextThatReadsBack) {
  EXPECT_EQ(FormatValue(0.1), "0.1");
  EXPECT_EQ(FormatValue(1.0), "1");
  EXPECT_EQ(FormatValue(0.005), "0.005");
  EXPECT_EQ(FormatValue(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(FormatValue(std::numeric_limits<double>::infinity()), "+Inf");
}

TEST(ExponentialBuckets, MultiplyByTheFactor) {
  EXPECT_EQ(ExponentialBuckets(0.5, 2, 4), (std::vector<double>{0.5, 1.0, 2.0, 4.0}));
}

TEST(RegistryDeathTest, AnInvalidNameIsAProgrammerError) {
  Registry r;
  EXPECT_DEATH(r.AddCounter("1bad", "x"), "check failed");
  EXPECT_DEATH(r.AddHistogram("h", "x", {1.0, 0.5}), "check failed");
}

}  // namespace
}  // namespace sprung::metrics
