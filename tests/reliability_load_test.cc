// Load (issue 9): 20 studies at once with 50 clients watching them, through a real
// coordinator, a real PostgreSQL and two real workers. No deadlock (every study and every
// watch ends, each study with its full budget stored once), fair progress (when the first
// study completes, every other one is well under way), a watcher that reads slowly and one
// that never reads do not hold their studies back (each study completes while its watcher is
// still behind), and the coordinator's memory stays bounded (VmHWM from /proc, recorded in
// docs/reliability.md, asserted only against a generous ceiling).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/cleanup/cleanup.h"
#include "absl/strings/numbers.h"
#include "absl/synchronization/notification.h"
#include "gmock/gmock.h"
#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "sprung/v1/studies.grpc.pb.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using testing::StudyCluster;

constexpr int kStudies = 20;
constexpr int kWatchers = 50;
constexpr int kPopulation = 20;
constexpr int kGenerations = 40;
constexpr absl::Duration kTimeout = absl::Minutes(2);

bool Terminal(v1::StudyState s) {
  return s == v1::COMPLETED || s == v1::FAILED || s == v1::CANCELLED;
}

// A /proc/<pid>/status field in kB ("VmRSS", "VmHWM"); -1 when missing.
long ProcStatusKb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) != 0) continue;
    std::string digits;
    for (char ch : line) {
      if (ch >= '0' && ch <= '9') digits += ch;
    }
    long kb = -1;
    return absl::SimpleAtoi(digits, &kb) ? kb : -1;
  }
  return -1;
}

// One WatchStudy stream on its own thread and client, recording what arrived. A slow reader
// stalls for `stall` on its first event and then takes `delay` over each one.
class Watcher {
 public:
  // After the first event a watcher with `stall` set reads nothing more until it is
  // notified; then (as every watcher) it waits `delay` after each event.
  Watcher(const std::string& address, std::string id, absl::Notification* stall,
          absl::Duration delay)
      : id_(std::move(id)), client_(address), thread_([this, stall, delay] {
          status_ = client_.Watch(id_, kTimeout, [=, this](const v1::ProgressEvent& e) {
            bool first = false;
            {
              std::lock_guard<std::mutex> lock(mu_);
              events_.push_back(e);
              first = events_.size() == 1;
            }
            if (Terminal(e.state())) terminal_seen_ = true;
            if (first && stall != nullptr) {
              (void)stall->WaitForNotificationWithTimeout(kTimeout);
            } else {
              absl::SleepFor(delay);
            }
          });
        }) {}
  void Join() { thread_.join(); }
  const std::string& id() const { return id_; }
  bool terminal_seen() const { return terminal_seen_; }
  // REQUIRES: Join() returned.
  const absl::Status& status() const { return status_; }
  const std::vector<v1::ProgressEvent>& events() const { return events_; }

 private:
  std::string id_;
  cli::StudiesClient client_;
  std::mutex mu_;
  std::vector<v1::ProgressEvent> events_;
  std::atomic<bool> terminal_seen_{false};
  absl::Status status_;
  std::thread thread_;
};

TEST(ReliabilityLoad, TwentyStudiesWithFiftyWatchersAllFinishFairlyWithBoundedMemory) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  const pid_t coordinator = c.coordinator()->process().pid();
  const long rss_idle = ProcStatusKb(coordinator, "VmRSS");
  ASSERT_GT(rss_idle, 0);

  std::vector<std::string> ids;
  for (int i = 0; i < kStudies; ++i) {
    v1::StudySpec spec = testing::ZdtStudy("load " + std::to_string(i), kPopulation, kGenerations);
    spec.set_seed(100 + i);
    auto study = c.client().Create(spec);
    ASSERT_TRUE(study.ok()) << study.status();
    ids.push_back(study->id());
  }
  const absl::Time start = absl::Now();

  // A watcher that never reads: the raw stream is opened and left alone until the end.
  auto channel = grpc::CreateChannel(c.coordinator()->address(), grpc::InsecureChannelCredentials());
  auto stub = v1::Studies::NewStub(channel);
  grpc::ClientContext stalled_context;
  stalled_context.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(2));
  v1::WatchStudyRequest stalled_request;
  stalled_request.set_id(ids[1]);
  auto stalled = stub->WatchStudy(&stalled_context, stalled_request);

  // 50 watchers over the 20 studies; the one on study 0 stalls for 2 s on its first event and
  // then reads one event every 50 ms (small events are buffered on the client side, so it
  // receives every one of them late rather than fewer).
  std::vector<std::unique_ptr<Watcher>> watchers;
  absl::Notification release_slow_watcher;
  // Released when study 0 ends, or when the test gives up earlier.
  absl::Cleanup release_on_exit = [&] {
    if (!release_slow_watcher.HasBeenNotified()) release_slow_watcher.Notify();
  };
  for (int w = 0; w < kWatchers; ++w) {
    const bool slow = w == 0;
    watchers.push_back(std::make_unique<Watcher>(
        c.coordinator()->address(), ids[w % kStudies], slow ? &release_slow_watcher : nullptr,
        slow ? absl::Milliseconds(50) : absl::ZeroDuration()));
  }

  // Poll until all are done, noting each completion time and, when the first one completes,
  // how far every other study has come.
  std::vector<double> finished_s(kStudies, -1.0);
  std::vector<int64_t> done_at_first(kStudies, -1);
  bool slow_watcher_behind = false;
  int finished = 0;
  long rss_peak_seen = 0;
  while (finished < kStudies && absl::Now() - start < kTimeout) {
    std::vector<v1::Study> now(kStudies);
    for (int i = 0; i < kStudies; ++i) {
      auto s = c.client().Get(ids[i]);
      ASSERT_TRUE(s.ok()) << s.status();
      now[i] = *s;
    }
    for (int i = 0; i < kStudies; ++i) {
      if (finished_s[i] >= 0 || !Terminal(now[i].state())) continue;
      ASSERT_EQ(now[i].state(), v1::COMPLETED) << now[i].message();
      finished_s[i] = absl::ToDoubleSeconds(absl::Now() - start);
      if (finished++ == 0) {
        for (int j = 0; j < kStudies; ++j) done_at_first[j] = now[j].evaluations_done();
      }
      if (i == 0) {
        slow_watcher_behind = !watchers[0]->terminal_seen();
        if (!release_slow_watcher.HasBeenNotified()) release_slow_watcher.Notify();
      }
    }
    rss_peak_seen = std::max(rss_peak_seen, ProcStatusKb(coordinator, "VmRSS"));
    absl::SleepFor(absl::Milliseconds(50));
  }
  ASSERT_EQ(finished, kStudies) << "studies still running after " << kTimeout;
  const long hwm = ProcStatusKb(coordinator, "VmHWM");

  // The slow watcher was still behind when its study completed, and the stalled stream,
  // read only now, ends with the terminal event.
  EXPECT_TRUE(slow_watcher_behind) << "study 0 waited for its slow watcher";
  v1::ProgressEvent event, last;
  int stalled_events = 0;
  while (stalled->Read(&event)) {
    last = event;
    ++stalled_events;
  }
  EXPECT_TRUE(stalled->Finish().ok());
  EXPECT_GE(stalled_events, 1);
  EXPECT_EQ(last.state(), v1::COMPLETED);

  // Every watch ends on COMPLETED; nothing deadlocked.
  for (auto& w : watchers) {
    w->Join();
    EXPECT_TRUE(w->status().ok()) << w->id() << ": " << w->status();
    ASSERT_FALSE(w->events().empty()) << w->id();
    EXPECT_EQ(w->events().back().state(), v1::COMPLETED) << w->id();
    EXPECT_EQ(w->events().back().evaluations_done(), kPopulation * kGenerations);
  }

  // Every study's budget is in the database once.
  for (const std::string& id : ids) {
    auto stored = testing::ReadStoredEvaluations(c.db(), id);
    ASSERT_TRUE(stored.ok()) << stored.status();
    EXPECT_EQ(stored->rows, kPopulation * kGenerations) << id;
    EXPECT_EQ(static_cast<int64_t>(stored->ids.size()), stored->rows) << id;
  }

  // Fairness: when the first study completed, every other had done at least a quarter of
  // its budget (round-robin progress gives nearly all of it; one study at a time would give
  // none to the last ones).
  const int64_t budget = kPopulation * kGenerations;
  const auto [lo, hi] = std::minmax_element(done_at_first.begin(), done_at_first.end());
  for (int i = 0; i < kStudies; ++i) {
    EXPECT_GE(done_at_first[i], budget / 4) << "study " << i << " starved";
  }
  const auto [first, last_done] = std::minmax_element(finished_s.begin(), finished_s.end());
  std::printf(
      "load: %d studies x %lld evaluations, %d watchers; completion %.2f .. %.2f s; at the "
      "first completion evaluations done %lld .. %lld of %lld; coordinator VmRSS idle %ld kB, "
      "peak seen %ld kB, VmHWM %ld kB\n",
      kStudies, static_cast<long long>(budget), kWatchers, *first, *last_done,
      static_cast<long long>(*lo), static_cast<long long>(*hi), static_cast<long long>(budget),
      rss_idle, rss_peak_seen, hwm);

  // Generous: the figure measured is recorded in docs/reliability.md.
  EXPECT_LT(hwm, 1024L * 1024L) << "coordinator peak RSS above 1 GiB";
}

}  // namespace
}  // namespace sprung
