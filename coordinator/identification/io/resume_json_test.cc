// Resuming the identification loop (resume.h, resume_json.h): from every resume point an
// uninterrupted run emits, written to JSON text and read back, the resumed run must return the
// same result, series included, and do only the work after the point plus one evaluation per
// step to simulate the stored steps' series again. Bad resume points are refused naming the
// path.
#include "coordinator/identification/io/resume_json.h"

#include <atomic>
#include <string>
#include <vector>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

using ::testing::HasSubstr;

// The quarter car with a hidden progressive stop; a short library keeps the test quick and
// still gives the loop two steps.
IdentificationProblem Problem() {
  IdentificationProblem p = testing::QuarterCarProblem(
      {{"bump_stop", "stop",
        {{"gap_compression", 0.012}, {"gap_rebound", 10.0}, {"k", 4.0e7}, {"exponent", 2.0}}}});
  p.sites.effects = {"bump_stop", "cubic_stiffness", "coulomb_friction"};
  return p;
}

struct LoopRun {
  IdentificationResult result;
  std::vector<std::string> points;  // resume points as JSON text
  std::vector<int> before;          // evaluations made before each point
  int evaluations = 0;              // every point evaluated, resume re-simulations included
};

LoopRun IdentifyCounting(const IdentificationProblem& problem, const ResumePoint* from) {
  LoopRun run;
  InProcessEvaluator evaluator(2);
  RunControl control;
  control.resume_from = from;
  control.on_evaluated = [&](const EvaluatedBatch& b) {
    run.evaluations += static_cast<int>(b.points->size());
    return absl::OkStatus();
  };
  control.on_resume_point = [&](const ResumePoint& p) {
    run.points.push_back(ResumeToJson(p).dump());
    run.before.push_back(run.evaluations);
  };
  absl::StatusOr<IdentificationResult> r = Identify(problem, evaluator, control);
  EXPECT_TRUE(r.ok()) << r.status();
  if (r.ok()) run.result = *std::move(r);
  return run;
}

TEST(ResumeTest, FromEveryResumePointTheResultIsTheUninterruptedOneWithOnlyTheRestDone) {
  const IdentificationProblem problem = Problem();
  const LoopRun whole = IdentifyCounting(problem, nullptr);
  ASSERT_EQ(whole.result.effects, std::vector<std::string>{"bump_stop"});
  // One point after the nominal fit, one after each step that followed.
  ASSERT_EQ(whole.points.size(), whole.result.steps.size());
  EXPECT_EQ(whole.evaluations, whole.result.evaluations);
  const nlohmann::json expected = ResultToJson(whole.result, /*with_series=*/true);
  for (std::size_t k = 0; k < whole.points.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "resumed from point " << k);
    absl::StatusOr<ResumePoint> point = ResumeFromJson(nlohmann::json::parse(whole.points[k]));
    ASSERT_TRUE(point.ok()) << point.status();
    ASSERT_EQ(point->steps.size(), k);
    const LoopRun resumed = IdentifyCounting(problem, &*point);
    // The same loop from the same numbers: equal by the determinism contract.
    EXPECT_TRUE(ResultToJson(resumed.result, true) == expected);
    // No point emitted twice: only the later ones.
    EXPECT_EQ(resumed.points.size(), whole.points.size() - k - 1);
    // The work after the point, and one series per stored step and the current one.
    EXPECT_EQ(resumed.evaluations, whole.evaluations - whole.before[k] + static_cast<int>(k) + 1);
    std::printf("point %zu: %d of %d evaluations done again (%zu kB of JSON)\n", k,
                resumed.evaluations, whole.evaluations, whole.points[k].size() / 1024);
  }
}

TEST(ResumeTest, ABadResumePointIsRefusedNamingThePath) {
  const LoopRun whole = IdentifyCounting(Problem(), nullptr);
  ASSERT_GE(whole.points.size(), 2u);
  nlohmann::json point = nlohmann::json::parse(whole.points[1]);
  point["current"]["parameters"][0].erase("targets");
  absl::StatusOr<ResumePoint> r = ResumeFromJson(point);
  EXPECT_TRUE(absl::IsInvalidArgument(r.status()));
  EXPECT_THAT(r.status().message(), HasSubstr("current.parameters[0].targets: missing"));

  point = nlohmann::json::parse(whole.points[1]);
  point["steps"][0]["parameters"].erase(0);
  r = ResumeFromJson(point);
  EXPECT_THAT(r.status().message(),
              HasSubstr("steps[0].parameters: do not match the step's fitted parameters"));

  point = nlohmann::json::parse(whole.points[1]);
  point["applied"][0]["free"][0]["lower"] = "low";
  r = ResumeFromJson(point);
  EXPECT_THAT(r.status().message(), HasSubstr("applied[0].free[0].lower: not a number"));

  EXPECT_THAT(ResumeFromJson(nlohmann::json::array()).status().message(),
              HasSubstr("resume point: not an object"));
}

}  // namespace
}  // namespace sprung::coordinator::identification
