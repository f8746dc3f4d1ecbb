// The automatic batch size (batch_size.h): a call holds about 5 ms of simulation, every slot
// gets two calls of a generation, and an unmeasured study starts at 16.
#include "coordinator/dispatch/batch_size.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

TEST(AutoBatchSize, HoldsAboutFiveMillisecondsOfSimulationPerCall) {
  // 66 us a candidate (the quarter car's second of road): ceil(5e-3 / 66e-6) = 76.
  EXPECT_EQ(AutoBatchSize(100000, 4, 66e-6), 76);
  // 10 ms a candidate: one per call; 1 us: 5,000, capped at 4,096.
  EXPECT_EQ(AutoBatchSize(100000, 4, 10e-3), 1);
  EXPECT_EQ(AutoBatchSize(1000000, 4, 1e-6), kMaxAutoBatchSize);
}

TEST(AutoBatchSize, GivesEverySlotTwoCallsOfTheGeneration) {
  // 512 candidates over 4 slots: at most ceil(512 / 8) = 64 a call, whatever the cost.
  EXPECT_EQ(AutoBatchSize(512, 4, 1e-6), 64);
  EXPECT_EQ(AutoBatchSize(3, 4, 1e-6), 1);
  EXPECT_EQ(AutoBatchSize(1, 1, 1e-6), 1);
  EXPECT_EQ(AutoBatchSize(0, 4, 1e-6), 1);
  EXPECT_EQ(AutoBatchSize(100, 0, 1e-6), 50);  // a pool of no slots counts as one
}

TEST(AutoBatchSize, StartsAtSixteenBeforeTheStudysFirstTimedCandidate) {
  EXPECT_EQ(AutoBatchSize(100000, 4, 0.0), kFirstBatchSize);
  EXPECT_EQ(AutoBatchSize(100000, 4, -1.0), kFirstBatchSize);
  EXPECT_EQ(AutoBatchSize(100000, 4, std::numeric_limits<double>::quiet_NaN()), kFirstBatchSize);
  EXPECT_EQ(AutoBatchSize(20, 4, 0.0), 3);  // and still two calls per slot
}

}  // namespace
}  // namespace sprung::coordinator
