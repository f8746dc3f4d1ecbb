// Placement of unheld studies on the least loaded replica, as every replica computes it.
#include "coordinator/study/placement.h"

#include <gtest/gtest.h>

namespace sprung::coordinator {
namespace {

TEST(PlaceStudies, EachStudyGoesToTheReplicaWithFewestCountingThosePlacedBeforeIt) {
  const auto where =
      PlaceStudies({"s4", "s1", "s3", "s2", "s5"}, {{"c", 0}, {"a", 2}, {"b", 1}});
  // c:0 -> s1 (c 1), b:1 c:1 -> b takes s2 (tie, smaller id), then a:2 b:2 c:1 -> c s3,
  // a:2 b:2 c:2 -> a s4, then b s5.
  EXPECT_EQ(where.at("s1"), "c");
  EXPECT_EQ(where.at("s2"), "b");
  EXPECT_EQ(where.at("s3"), "c");
  EXPECT_EQ(where.at("s4"), "a");
  EXPECT_EQ(where.at("s5"), "b");
}

TEST(PlaceStudies, TheAnswerDoesNotDependOnTheOrderEitherListCameIn) {
  const auto one = PlaceStudies({"x", "y", "z"}, {{"a", 1}, {"b", 0}});
  const auto two = PlaceStudies({"z", "x", "y"}, {{"b", 0}, {"a", 1}});
  EXPECT_EQ(one, two);
}

TEST(PlaceStudies, NoReplicasPlaceNothing) { EXPECT_TRUE(PlaceStudies({"s1"}, {}).empty()); }

TEST(LoadsFromLeases, CountsOnlyRunningLeasesOfLiveReplicasAndAlwaysListsTheAskingOne) {
  const std::vector<storage::ReplicaRecord> live = {{"a", 5000}, {"b", 5000}};
  const std::vector<storage::Lease> leases = {
      {"s1", "a", 1, 2000},  // running
      {"s2", "a", 1, 900},   // expired at now 1000
      {"s3", "b", 3, 2000},
      {"s4", "b", 1, 2000},
      {"s5", "gone", 1, 2000},  // a holder that is no longer announced
      {"s6", "me", 2, 2000},
  };
  const std::vector<ReplicaLoad> loads = LoadsFromLeases(live, leases, "me", 1000);
  ASSERT_EQ(loads.size(), 3u);
  EXPECT_EQ(loads[0].holder, "a");
  EXPECT_EQ(loads[0].studies, 1);
  EXPECT_EQ(loads[1].holder, "b");
  EXPECT_EQ(loads[1].studies, 2);
  EXPECT_EQ(loads[2].holder, "me");
  EXPECT_EQ(loads[2].studies, 1);
}

}  // namespace
}  // namespace sprung::coordinator
