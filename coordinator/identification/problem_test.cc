// Bad input is refused with INVALID_ARGUMENT naming the field, before any simulation.
#include "coordinator/identification/problem.h"

#include <cmath>
#include <string>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

IdentificationProblem Valid() {
  IdentificationProblem p;
  p.model = {"quarter_car", {}, {}};
  Record r;
  r.name = "run";
  for (int k = 0; k < 64; ++k) {
    r.time.push_back(k * 0.01);
    r.columns["road"].push_back(0.001 * std::sin(k * 0.3));
    r.columns["acc"].push_back(0.1 * std::sin(k * 0.3 + 0.2));
  }
  p.records = {r};
  p.inputs = {{"road", "road"}};
  p.outputs = {{"acc", "body_acc"}};
  p.parameters = {{"cs", {}, 500.0, 8000.0, 3000.0}};
  p.fit = {"run", 0.0, 0.4};
  p.validation = {"run", 0.4, 0.0};
  return p;
}

void ExpectRefused(const IdentificationProblem& p, const std::string& field) {
  const absl::Status s = ValidateProblem(p);
  EXPECT_TRUE(absl::IsInvalidArgument(s)) << s;
  EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
}

TEST(ProblemTest, AcceptsAValidProblem) { EXPECT_TRUE(ValidateProblem(Valid()).ok()); }

TEST(ProblemTest, RefusesAnUnknownChannelOutputOrColumn) {
  IdentificationProblem p = Valid();
  p.inputs[0].target = "front_road";
  ExpectRefused(p, "inputs[0].target: unknown input channel 'front_road'");
  p = Valid();
  p.outputs[0].target = "seat_acc";
  ExpectRefused(p, "outputs[0].target: unknown output 'seat_acc'");
  p = Valid();
  p.outputs[0].column = "accel";
  ExpectRefused(p, "outputs[0].column: unknown column 'accel'");
}

TEST(ProblemTest, RefusesRaggedNonMonotonicAndNonFiniteRecords) {
  IdentificationProblem p = Valid();
  p.records[0].columns["road"].pop_back();
  ExpectRefused(p, "records[0].columns.road: has 63 samples but time has 64");
  p = Valid();
  std::swap(p.records[0].time[10], p.records[0].time[11]);
  ExpectRefused(p, "records[0].time[11]: not after the previous sample");
  p = Valid();
  p.records[0].columns["acc"][5] = NAN;
  ExpectRefused(p, "records[0].columns.acc[5]: not finite");
}

TEST(ProblemTest, RefusesBadParametersAndWindows) {
  IdentificationProblem p = Valid();
  p.parameters[0].lower = 9000.0;
  ExpectRefused(p, "parameters[0].lower: lower 9000 > upper 8000");
  p = Valid();
  p.parameters[0].name = "damping";
  ExpectRefused(p, "parameters[0].targets[0]: unknown parameter 'damping'");
  p = Valid();
  p.validation.record = "other";
  ExpectRefused(p, "validation.record: unknown record 'other'");
  p = Valid();
  p.sites.effects = {"magic"};
  ExpectRefused(p, "sites.effects[0]: unknown effect 'magic'");
}

TEST(ProblemTest, RefusesBadAcceptanceRulesAndStartBudgetNamingTheField) {
  IdentificationProblem p = Valid();
  p.acceptance.structure_ratio = 0.5;
  ExpectRefused(p, "acceptance.structure_ratio: must be >= 1 (got 0.5)");
  p = Valid();
  p.acceptance.max_base_move = 0.0;
  ExpectRefused(p, "acceptance.max_base_move: must be > 0 (got 0)");
  p = Valid();
  p.acceptance.min_validation_gain = 1.5;
  ExpectRefused(p, "acceptance.min_validation_gain: must be in [0, 1) (got 1.5)");
  p = Valid();
  p.acceptance.min_z = -1.0;
  ExpectRefused(p, "acceptance.min_z: must be >= 0 (got -1)");
  p = Valid();
  p.budget.max_step = -1e-4;
  ExpectRefused(p, "budget.max_step: must be >= 0 and finite, s (got -0.0001)");
  p = Valid();
  p.budget.max_step = INFINITY;
  ExpectRefused(p, "budget.max_step: must be >= 0 and finite, s (got inf)");
  p = Valid();
  p.budget.start_generations = -1;
  const absl::Status s = ValidateProblem(p);
  EXPECT_NE(std::string(s.message()).find("start_generations >= 0"), std::string::npos) << s;
}

std::string Refusal(const IdentificationProblem& p) {
  const absl::Status s = ValidateProblem(p);
  EXPECT_TRUE(absl::IsInvalidArgument(s)) << s;
  return std::string(s.message());
}

TEST(ProblemTest, UnknownNamesSuggestTheNearestAndListTheKnown) {
  IdentificationProblem p = Valid();
  p.inputs[0].target = "Road";
  EXPECT_EQ(Refusal(p),
            "inputs[0].target: unknown input channel 'Road' of model quarter_car (did you mean "
            "'road'? known: road)");
  p = Valid();
  p.outputs[0].target = "body_acc_";
  EXPECT_EQ(Refusal(p).rfind("outputs[0].target: unknown output 'body_acc_' of model quarter_car "
                             "(did you mean 'body_acc'? known: body_disp, body_vel, body_acc, ",
                             0),
            0u)
      << Refusal(p);
  p = Valid();
  p.outputs[0].column = "ac";
  EXPECT_EQ(Refusal(p),
            "outputs[0].column: unknown column 'ac' of record 'run' (did you mean 'acc'? known: "
            "acc, road)");
  p = Valid();
  p.parameters[0].name = "css";
  EXPECT_EQ(Refusal(p),
            "parameters[0].targets[0]: unknown parameter 'css' of model quarter_car (did you "
            "mean 'cs'? known: ms, mu, ks, cs, kt, ct, output_delay, input_lag)");
  p = Valid();
  p.validation.record = "runn";
  EXPECT_EQ(Refusal(p), "validation.record: unknown record 'runn' (did you mean 'run'? known: run)");
  p = Valid();
  p.sites.effects = {"coulomb_frictoin"};
  EXPECT_EQ(Refusal(p).rfind("sites.effects[0]: unknown effect 'coulomb_frictoin' (did you mean "
                             "'coulomb_friction'? known: cubic_stiffness, ",
                             0),
            0u)
      << Refusal(p);
  p = Valid();
  p.sites.damping_parameter = "c";
  EXPECT_EQ(Refusal(p),
            "sites.damping_parameter: unknown parameter 'c' (did you mean 'cs'? known: cs)");
  p = Valid();
  p.sites.scaled_connection = "suspensoin";
  EXPECT_EQ(Refusal(p),
            "sites.scaled_connection: unknown connection 'suspensoin' (did you mean "
            "'suspension'? known: suspension, tyre)");
}

TEST(ProblemTest, IdentifyRefusesBadInputBeforeSimulating) {
  IdentificationProblem p = Valid();
  p.parameters[0].targets = {"cs", "bogus"};
  InProcessEvaluator evaluator(1);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(absl::IsInvalidArgument(r.status())) << r.status();
  EXPECT_NE(r.status().message().find("parameters[0].targets[1]"), std::string::npos);
}

// Spreadsheet exports: quoted header, trailing commas, an empty column not asked for.
TEST(ProblemTest, ParsesSpreadsheetCsvAndRefusesRaggedOrNonMonotonicRows) {
  const std::string good = "\"t\",\"D\",\"fs\",\"F\",\n0,1,3,10,\n0.5,2,,20,\n1,3,,30,\n";
  absl::StatusOr<Record> r = ParseRecordCsv(good, "rec", "t", {"D", "F"}, 0.0, "rec.csv");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->time.size(), 3u);
  EXPECT_EQ(r->columns.at("F")[2], 30.0);
  const std::string ragged = "t,D,F\n0,1,10\n0.5,2\n";
  EXPECT_TRUE(absl::IsInvalidArgument(
      ParseRecordCsv(ragged, "rec", "t", {"D", "F"}, 0.0, "rec.csv").status()));
  const std::string backwards = "t,D,F\n0,1,10\n0.5,2,20\n0.4,3,30\n";
  const absl::Status s = ParseRecordCsv(backwards, "rec", "t", {"D"}, 0.0, "rec.csv").status();
  EXPECT_TRUE(absl::IsInvalidArgument(s));
  EXPECT_NE(s.message().find("rec.csv:4"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace sprung::coordinator::identification
