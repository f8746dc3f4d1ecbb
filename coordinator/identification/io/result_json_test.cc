// ResultFromJson reads back what ResultToJson(r, true) writes: the JSON and the HTML report of
// the parsed result equal the original's, and a malformed document names the bad field.
#include "coordinator/identification/io/result_json.h"

#include <cmath>

#include "coordinator/identification/io/report_html.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// Every field set, with values that need all 17 digits and a NaN (an unidentifiable
// parameter's standard error).
IdentificationResult FullResult() {
  IdentificationResult r;
  r.name = "quarter car <bump>";
  r.effects = {"bump_stop"};
  r.initial_validation_error = 0.1 + 0.2;
  r.final_validation_error = 1.0 / 3.0;
  r.evaluations = 321;
  for (int i = 0; i < 2; ++i) {
    Step s;
    s.index = i;
    s.effect = i == 0 ? "" : "bump_stop";
    s.description = i == 0 ? "nominal model" : "progressive stop & gap";
    s.fit.parameters = {{"ks", 29300.123456789, 12.5, 10000, 60000},
                        {"cs", 3000.0 + i / 7.0, i == 0 ? std::nan("") : 4.25, 500, 8000}};
    s.fit.correlation = {{1.0, -0.42 - i}, {-0.42 - i, 1.0}};
    s.fit.warnings = {"cs near its bound"};
    s.fit.constraints = {{"travel", 0.0213, 0.02, false, 0.0013}};
    s.fit.fit_error = 0.05 / (i + 1);
    s.fit.validation_error = 0.06 / (i + 1);
    s.fit.bic = -1234.5678 - 100 * i;
    s.fit.n = 1000;
    s.fit.k = 2 + 3 * i;
    s.fit.lm_iterations = 17 + i;
    s.fit.condition = 1.5e7;
    s.model.topology = "quarter_car";
    s.model.parameters = {{"ks", 29300.0}, {"cs", 3000.0}};
    if (i == 1) {
      s.model.connections = {{"suspension", true,
                              {{"bump_stop", "bump_stop_suspension",
                                {{"delta_ref", 0.005}, {"gap", 0.012}}}}}};
      s.moved = {{"ks", 0.0125}, {"cs", -0.031}};  // not in key order
    }
    s.delta_bic = i == 0 ? 0.0 : -100.0;
    s.candidates = {{"bump_stop", "stop", 0.02, 0.61, true, 0.01, 0.012, -120.5, i == 0,
                     "accepted: validation -40 %"},
                    {"coulomb_friction", "friction", 0.04, 0.005, false, 0, 0, 0, false,
                     "explains < 1 %"}};
    Diagnosis& d = s.diagnosis;
    d.sample_rate = 100.0;
    for (int k = 0; k < 50; ++k) {
      d.measured.push_back(std::sin(0.1 * k));
      d.simulated.push_back(std::sin(0.1 * k + 0.01 * (i + 1)));
      d.residual.push_back(d.measured.back() - d.simulated.back());
      d.deflection.push_back(0.001 * k);
      d.velocity.push_back(0.1 * std::cos(0.1 * k));
      d.validation_measured.push_back(std::cos(0.2 * k));
      d.validation_simulated.push_back(std::cos(0.2 * k + 0.02));
    }
    for (int k = 1; k <= 20; ++k) {
      d.frequency.push_back(2.5 * k);
      d.residual_psd.push_back(1e-6 / k);
      d.measured_psd.push_back(1e-3 / (k * k));
    }
    s.evaluations = 150 + i;
    r.steps.push_back(std::move(s));
  }
  return r;
}

TEST(ResultJsonTest, ReadsBackWhatItWritesAndTheReportIsTheSame) {
  const IdentificationResult original = FullResult();
  const nlohmann::json written = ResultToJson(original, true);
  // Through text, as the coordinator stores it.
  absl::StatusOr<IdentificationResult> parsed =
      ResultFromJson(nlohmann::json::parse(written.dump()));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(ResultToJson(*parsed, true), written);
  EXPECT_EQ(ResultToJson(*parsed, false).dump(2), ResultToJson(original, false).dump(2));
  EXPECT_EQ(ReportHtml(*parsed, "body_acc", "note"), ReportHtml(original, "body_acc", "note"));
  ASSERT_EQ(parsed->steps.size(), 2u);
  EXPECT_TRUE(std::isnan(parsed->steps[0].fit.parameters[1].std_error));
  EXPECT_EQ(parsed->steps[1].model.connections[0].elements[0].parameters.at("gap"), 0.012);
  EXPECT_EQ(parsed->steps[1].diagnosis.validation_simulated,
            original.steps[1].diagnosis.validation_simulated);
}

TEST(ResultJsonTest, TheStepObjectIsResultToJsonsStep) {
  const IdentificationResult r = FullResult();
  EXPECT_EQ(StepToJson(r.steps[1], false), ResultToJson(r, false)["steps"][1]);
  EXPECT_EQ(StepToJson(r.steps[1], true), ResultToJson(r, true)["steps"][1]);
  EXPECT_FALSE(StepToJson(r.steps[1], false).contains("diagnosis"));
}

// Written without series, a result still reads back (empty diagnosis).
TEST(ResultJsonTest, ReadsAResultWrittenWithoutSeries) {
  absl::StatusOr<IdentificationResult> parsed = ResultFromJson(ResultToJson(FullResult(), false));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_TRUE(parsed->steps[1].diagnosis.measured.empty());
  EXPECT_EQ(ResultToJson(*parsed, false), ResultToJson(FullResult(), false));
}

std::string ErrorOf(const nlohmann::json& j) {
  absl::Status s = ResultFromJson(j).status();
  EXPECT_TRUE(absl::IsInvalidArgument(s)) << s;
  return std::string(s.message());
}

TEST(ResultJsonTest, AMalformedResultNamesTheField) {
  const nlohmann::json good = ResultToJson(FullResult(), true);
  nlohmann::json j = good;
  j["steps"][1].erase("fit_error");
  EXPECT_EQ(ErrorOf(j), "steps[1].fit_error: missing");
  j = good;
  j["steps"][0]["parameters"][1]["value"] = "fast";
  EXPECT_EQ(ErrorOf(j), "steps[0].parameters[1].value: not a number");
  j = good;
  j["steps"][1]["diagnosis"]["residual_psd"][3] = true;
  EXPECT_EQ(ErrorOf(j), "steps[1].diagnosis.residual_psd[3]: not a number");
  j = good;
  j["steps"][1]["model"]["connections"][0]["elements"][0].erase("type");
  EXPECT_EQ(ErrorOf(j), "steps[1].model.connections[0].elements[0].type: missing");
  j = good;
  j["steps"][0]["correlation"][1] = 5;
  EXPECT_EQ(ErrorOf(j), "steps[0].correlation[1]: not an array");
  j = good;
  j["steps"][0]["candidates"][0]["accepted"] = 1;
  EXPECT_EQ(ErrorOf(j), "steps[0].candidates[0].accepted: not a boolean");
  j = good;
  j["steps"] = nlohmann::json::object();
  EXPECT_EQ(ErrorOf(j), "steps: not an array");
  j = good;
  j.erase("effects");
  EXPECT_EQ(ErrorOf(j), "effects: missing");
  EXPECT_EQ(ErrorOf(nlohmann::json::array()), "result: not an object");
}

}  // namespace
}  // namespace sprung::coordinator::identification
