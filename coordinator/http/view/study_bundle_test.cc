#include "coordinator/http/view/study_bundle.h"

#include <set>
#include <tuple>
#include <vector>

#include "gtest/gtest.h"

namespace sprung::view {
namespace {

v1::StudySpec TwoObjectives() {
  v1::StudySpec spec;
  auto* f1 = spec.add_objectives();
  f1->set_name("f1");  // minimised
  auto* f2 = spec.add_objectives();
  f2->set_name("f2");
  f2->set_sense(v1::Objective::MAXIMIZE);
  return spec;
}

v1::StoredEvaluation Row(int generation, const std::string& status, double f1, double f2) {
  v1::StoredEvaluation e;
  e.set_generation(generation);
  e.set_status(status);
  e.add_objectives(f1);
  e.add_objectives(f2);
  return e;
}

TEST(ConvergenceAccumulator, KeepsTheBestSoFarInEachObjectivesSenseAndCountsOnlyOkRows) {
  ConvergenceAccumulator acc(TwoObjectives());
  acc.Add(Row(0, "ok", 3.0, 1.0));
  acc.Add(Row(0, "failed", -100.0, 100.0));  // ignored: not ok
  acc.Add(Row(1, "ok", 4.0, 5.0));
  acc.Add(Row(2, "ok", 2.0, 2.0));
  const nlohmann::json j = acc.ToJson({{1, 10.5}});
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["evaluations"], 1);
  EXPECT_EQ(j[0]["best"], nlohmann::json({3.0, 1.0}));
  EXPECT_TRUE(j[0]["hypervolume"].is_null());
  EXPECT_EQ(j[1]["evaluations"], 2);
  EXPECT_EQ(j[1]["best"], nlohmann::json({3.0, 5.0}));  // f1 did not improve, f2 did
  EXPECT_EQ(j[1]["hypervolume"], 10.5);
  EXPECT_EQ(j[2]["best"], nlohmann::json({2.0, 5.0}));
}

TEST(ConvergenceAccumulator, RowsAddedInAnyOrderGiveTheSameHistory) {
  ConvergenceAccumulator forward(TwoObjectives());
  ConvergenceAccumulator backward(TwoObjectives());
  const std::vector<v1::StoredEvaluation> rows = {Row(0, "ok", 5, 0), Row(1, "ok", 1, 1),
                                                  Row(2, "invalid", 0, 9), Row(2, "ok", 3, 4)};
  for (const auto& r : rows) forward.Add(r);
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) backward.Add(*it);
  EXPECT_EQ(forward.ToJson({}), backward.ToJson({}));
}

TEST(HypervolumeSampleGenerations, EveryGenerationWhileFewThenAStableSubsetAndTheLast) {
  EXPECT_EQ(HypervolumeSampleGenerations(-1, 10), std::vector<int>{});
  EXPECT_EQ(HypervolumeSampleGenerations(4, 10), (std::vector<int>{0, 1, 2, 3, 4}));
  const auto a = HypervolumeSampleGenerations(999, 50);
  const auto b = HypervolumeSampleGenerations(1999, 50);
  EXPECT_LE(a.size(), 50u);
  EXPECT_LE(b.size(), 50u);
  EXPECT_EQ(a.back(), 999);
  EXPECT_EQ(b.back(), 1999);
  // As the study grows the sampled generations (but the last) were sampled before, so their
  // hypervolumes are never read again.
  const std::set<int> earlier(a.begin(), a.end());
  for (size_t i = 0; i + 1 < b.size() && b[i] <= 999; ++i) EXPECT_TRUE(earlier.count(b[i])) << b[i];
}

TEST(TopsisOfFront, RanksTheFrontWithMinimisedObjectivesAsCosts) {
  v1::StudySpec spec = TwoObjectives();
  spec.mutable_objectives(1)->set_sense(v1::Objective::MINIMIZE);
  v1::ParetoFront front;
  for (auto [id, f1, f2] : {std::tuple{1, 1.0, 9.0}, {2, 3.0, 3.0}, {3, 9.0, 1.0}}) {
    auto* p = front.add_points();
    p->set_eval_id(id);
    p->add_objectives(f1);
    p->add_objectives(f2);
  }
  const nlohmann::json t = TopsisOfFront(spec, front);
  ASSERT_FALSE(t.contains("error")) << t.dump();
  // The balanced point is nearest the ideal (1, 1) and farthest from the anti-ideal (9, 9).
  EXPECT_EQ(t["order"][0], "#2");
  EXPECT_EQ(TopsisOfFront(spec, v1::ParetoFront()).contains("error"), true);
}

}  // namespace
}  // namespace sprung::view
