#include "coordinator/analysis/sweep.h"

#include "coordinator/analysis/topsis.h"
#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

// Ref. 004's two sweeps of the sports-car quarter car.
SweepPlanOptions Seed004Plan() {
  SweepPlanOptions plan;
  plan.nominal = {{"ms", 395}, {"mu", 38}, {"ks", 29300}, {"cs", 3000}, {"kt", 290000}};
  SweepAxis ks;
  ks.parameter = "ks";
  ks.start = 10000;
  ks.stop = 200000;
  ks.step = 10000;
  ks.hold = {{"cs", 1000}};
  SweepAxis cs;
  cs.parameter = "cs";
  cs.start = 500;
  cs.stop = 10000;
  cs.step = 500;
  cs.hold = {{"ks", 100000}};
  plan.axes = {ks, cs};
  return plan;
}

TEST(Sweep, Seed004sSweepsHaveTwentyPointsEach) {
  const std::vector<SweepCandidate> candidates = PlanSweeps(Seed004Plan()).value();
  ASSERT_EQ(candidates.size(), 40u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(candidates[i].parameter, "ks");
    EXPECT_EQ(candidates[i].value, 10000.0 * (i + 1));
    EXPECT_EQ(candidates[i].parameters.at("cs"), 1000);  // held, not the nominal 3000
    EXPECT_EQ(candidates[i].parameters.at("ms"), 395);
    EXPECT_EQ(candidates[20 + i].parameter, "cs");
    EXPECT_EQ(candidates[20 + i].value, 500.0 * (i + 1));
    EXPECT_EQ(candidates[20 + i].parameters.at("ks"), 100000);
  }
  EXPECT_EQ(candidates[14].id, "ks=150000");
  EXPECT_EQ(candidates.back().parameters.at("cs"), 10000);
}

TEST(Sweep, CountSpacesPointsEvenlyAndIncludesBothEnds) {
  SweepAxis axis;
  axis.parameter = "x";
  axis.start = 1;
  axis.stop = 2;
  axis.count = 5;
  EXPECT_EQ(SweepValues(axis), (std::vector<double>{1, 1.25, 1.5, 1.75, 2}));
  axis.count.reset();
  axis.step = 0.3;  // 1, 1.3, 1.6, 1.9: 2 is not on the grid
  EXPECT_EQ(SweepValues(axis).size(), 4u);
  axis.start = 2;
  axis.stop = 1;
  axis.step = -0.25;  // descending
  EXPECT_EQ(SweepValues(axis).size(), 5u);
}

TEST(Sweep, RefusesAStepThatLeadsAwayNamingTheAxis) {
  SweepPlanOptions plan = Seed004Plan();
  plan.axes[1].step = -500;
  absl::Status status = plan.Validate();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("axes[1].step (cs)"), std::string::npos) << status;
  plan = Seed004Plan();
  plan.axes[0].count = 3;  // both step and count
  EXPECT_FALSE(plan.Validate().ok());
}

// The table's rows of one sweep go straight into TOPSIS; a made-up metric that falls with
// the value makes the last candidate the pick.
TEST(Sweep, TableOfOneAxisFeedsTopsis) {
  SweepTable table;
  table.metrics = {"body_acc", "travel"};
  table.candidates = PlanSweeps(Seed004Plan()).value();
  for (const SweepCandidate& c : table.candidates) {
    table.values.push_back({1.0 / c.value, 1.0 / c.value + 1.0});
  }
  std::vector<int> rows;
  const Matrix matrix = SweepDecisionMatrix(table, "cs", &rows).value();
  ASSERT_EQ(matrix.size(), 20u);
  EXPECT_EQ(rows.front(), 20);
  const TopsisResult result =
      Topsis(matrix, {{"body_acc", CriterionSense::kCost}, {"travel", CriterionSense::kCost}}, {})
          .value();
  EXPECT_EQ(table.candidates[rows[result.order[0]]].id, "cs=10000");
  EXPECT_EQ(SweepDecisionMatrix(table, "kt", &rows).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace sprung::analysis
