#include "coordinator/algorithms/variables.h"

#include <cmath>
#include <set>

#include "coordinator/algorithms/binary_coding.h"
#include "coordinator/algorithms/state_codec.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

TEST(Repair, ClampsRoundsAndSnapsToLevels) {
  const Variable continuous{"c", -1.0, 2.0, false, {}};
  EXPECT_EQ(RepairValue(continuous, 5.0), 2.0);
  EXPECT_EQ(RepairValue(continuous, -3.0), -1.0);
  EXPECT_EQ(RepairValue(continuous, 0.25), 0.25);
  const Variable integer{"n", 0.5, 3.2, true, {}};
  EXPECT_EQ(RepairValue(integer, 0.6), 1.0);  // round(0.6) = 1
  EXPECT_EQ(RepairValue(integer, 0.5), 1.0);  // round(0.5) = 1 (away from zero)
  EXPECT_EQ(RepairValue(integer, 3.2), 3.0);
  const Variable levels{"l", 0.0, 10.0, false, {1.0, 2.0, 8.0}};
  EXPECT_EQ(RepairValue(levels, 0.0), 1.0);
  EXPECT_EQ(RepairValue(levels, 1.5), 1.0);  // ties to the lower level
  EXPECT_EQ(RepairValue(levels, 5.1), 8.0);
  EXPECT_EQ(RepairValue(levels, 10.0), 8.0);
}

TEST(ValidateProblem, NamesTheBadVariable) {
  Problem p;
  p.variables = {Variable{"ok", 0, 1, false, {}}, Variable{"k_spring", 0, 1, false, {0.5, 0.2}}};
  const absl::Status s = ValidateProblem(p);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("variables[1] (\"k_spring\")"), std::string::npos) << s;
  p.variables[1] = Variable{"n", 0.2, 0.8, true, {}};
  EXPECT_NE(ValidateProblem(p).message().find("no whole number"), std::string::npos);
  p.variables.pop_back();
  p.num_objectives = 0;
  EXPECT_NE(ValidateProblem(p).message().find("num_objectives"), std::string::npos);
}

TEST(RandomPoint, SamplesInsideTheDomainAndOnLevels) {
  const std::vector<Variable> vars = {Variable{"c", -1, 1, false, {}},
                                      Variable{"n", 2, 4, true, {}},
                                      Variable{"l", 0, 9, false, {0, 3, 9}}};
  Random rng(1);
  std::set<double> integers, levels;
  for (int i = 0; i < 200; ++i) {
    const std::vector<double> x = RandomPoint(vars, rng);
    EXPECT_GE(x[0], -1.0);
    EXPECT_LT(x[0], 1.0);
    integers.insert(x[1]);
    levels.insert(x[2]);
  }
  EXPECT_EQ(integers, (std::set<double>{2, 3, 4}));
  EXPECT_EQ(levels, (std::set<double>{0, 3, 9}));
}

TEST(BinaryCoding, ReachesBothBoundsAndEveryDiscreteValue) {
  const std::vector<Variable> vars = {Variable{"c", -2, 2, false, {}},
                                      Variable{"n", 0, 4, true, {}},
                                      Variable{"l", 0, 9, false, {0, 3, 9}}};
  const BinaryCoding coding(vars, 8, /*gray=*/true);
  EXPECT_EQ(coding.num_bits(), 8 + 3 + 2);
  Chromosome zeros(coding.num_bits(), 0);
  EXPECT_EQ(coding.Decode(zeros), (std::vector<double>{-2, 0, 0}));
  // Gray 1000...0 is binary 1111...1: the top of every gene.
  Chromosome top(coding.num_bits(), 0);
  top[0] = top[8] = top[11] = 1;
  EXPECT_EQ(coding.Decode(top), (std::vector<double>{2, 4, 9}));
  std::set<double> integers;
  for (int k = 0; k < 8; ++k) {
    Chromosome c = zeros;
    c[8] = (k >> 2) & 1;
    c[9] = (k >> 1) & 1;
    c[10] = k & 1;
    integers.insert(coding.Decode(c)[1]);
  }
  EXPECT_EQ(integers, (std::set<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(BinaryCoding::FromString(BinaryCoding::ToString(top)), top);
}

TEST(StateCodec, DoublesRoundTripBitForBit) {
  const std::vector<double> values = {
      0.1, -0.0, 1e-310, INFINITY, -INFINITY, 1.0 / 3.0, std::nextafter(1.0, 2.0)};
  const std::vector<double> back =
      DoublesFromJson(nlohmann::json::parse(DoublesToJson(values).dump()));
  ASSERT_EQ(back.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(DoubleToHex(back[i]), DoubleToHex(values[i]));
  }
  EXPECT_EQ(DoubleToHex(1.0), "3ff0000000000000");
  EXPECT_TRUE(std::isnan(DoubleFromHex(DoubleToHex(NAN))));
}

}  // namespace
}  // namespace sprung::coordinator
