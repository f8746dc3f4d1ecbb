// The real `sprung identify` binary offline, where a user starts: the example spec on the
// independent (numpy RK4) record of a quarter car with a hidden progressive bump stop
// (examples/data/quarter-car-bump-stop.py: ks 29300 N/m, cs 3000 N s/m, gap 12 mm, exponent 2,
// 1 % noise). The loop must name the effect, at least halve the validation error and recover
// the truth within 5 %; the report must be one self-contained page; bad specs are usage errors
// naming the field.
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Example() {
  return testing::SourceDir().value() + "/examples/identify-quarter-car-bump-stop.yaml";
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "-" + std::to_string(::getpid())))
      .string();
}

// One run of the example for the file: its JSON and report.
struct ExampleRun {
  testing::CommandResult result;
  json output;
  std::string report;
};

const ExampleRun& RunExample() {
  static const auto* run = [] {
    auto* r = new ExampleRun;
    const std::string report = TempPath("identify-report.html");
    absl::StatusOr<testing::CommandResult> c = testing::RunSprung(
        {"identify", Example(), "--json", "--quiet", "--report", report}, absl::Minutes(10));
    EXPECT_TRUE(c.ok()) << c.status();
    if (c.ok()) r->result = *c;
    r->output = json::parse(r->result.stdout_text, nullptr, false);
    std::ifstream in(report);
    std::ostringstream text;
    text << in.rdbuf();
    r->report = text.str();
    std::filesystem::remove(report);
    return r;
  }();
  return *run;
}

double Parameter(const json& step, const std::string& name) {
  for (const json& p : step["parameters"]) {
    if (p["name"] == name) return p["value"].get<double>();
  }
  ADD_FAILURE() << "no parameter " << name << " in " << step["parameters"].dump();
  return 0.0;
}

TEST(CliIdentify, FindsTheHiddenBumpStopOfTheScipyRecordAndRecoversTheTruthWithin5Percent) {
  const ExampleRun& run = RunExample();
  ASSERT_EQ(run.result.exit.code, 0) << run.result.stderr_text;
  ASSERT_TRUE(run.output.is_object()) << run.result.stdout_text.substr(0, 300);
  EXPECT_EQ(run.output["effects"], json::array({"bump_stop"}));
  const double before = run.output["initial_validation_error"].get<double>();
  const double after = run.output["final_validation_error"].get<double>();
  EXPECT_LT(after, 0.5 * before);
  const json& last = run.output["steps"].back();
  EXPECT_NEAR(Parameter(last, "ks"), 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(Parameter(last, "cs"), 3000.0, 0.05 * 3000.0);
  EXPECT_NEAR(Parameter(last, "bump_stop.gap"), 0.012, 0.05 * 0.012);
  EXPECT_NEAR(Parameter(last, "bump_stop.exponent"), 2.0, 0.05 * 2.0);
  // Every step reports its errors and the criterion.
  for (const json& step : run.output["steps"]) {
    EXPECT_TRUE(step["fit_error"].is_number());
    EXPECT_TRUE(step["validation_error"].is_number());
    EXPECT_TRUE(step["bic"].is_number());
  }
  std::printf("validation error %.4f -> %.4f, %d evaluations\n", before, after,
              run.output["evaluations"].get<int>());
}

TEST(CliIdentify, ReportIsOneSelfContainedPageWithPlotsAndTheStepTable) {
  const ExampleRun& run = RunExample();
  ASSERT_EQ(run.result.exit.code, 0) << run.result.stderr_text;
  EXPECT_THAT(run.report, HasSubstr("<svg"));
  EXPECT_THAT(run.report, HasSubstr("bump_stop"));
  EXPECT_THAT(run.report, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(run.report, Not(HasSubstr("href=\"http")));
  EXPECT_THAT(run.report, Not(HasSubstr("<script src")));
}

// A spec that differs from the example in one place, with the CSV path made absolute.
std::string SpoiledSpec(const std::string& name, const std::function<void(json*)>& spoil) {
  json spec = {
      {"name", "spoiled"},
      {"model", {{"topology", "quarter_car"}}},
      {"records",
       {{{"name", "drive"},
         {"csv", testing::SourceDir().value() + "/examples/data/quarter-car-bump-stop.csv"},
         {"time_column", "t"}}}},
      {"inputs", {{{"column", "road"}, {"target", "road"}}}},
      {"outputs", {{{"column", "body_acc"}, {"target", "body_acc"}}}},
      {"parameters", {{{"name", "ks"}, {"lower", 10000}, {"upper", 60000}}}},
      {"fit", {{"record", "drive"}, {"t_end", 5}}},
      {"validation", {{"record", "drive"}, {"t_start", 5}}}};
  spoil(&spec);
  const std::string path = TempPath(name + ".json");
  std::ofstream(path) << spec.dump();
  return path;
}

TEST(CliIdentify, BadSpecsAreUsageErrorsNamingTheField) {
  const std::vector<std::pair<std::string, std::function<void(json*)>>> cases = {
      {"parameters[0].lower", [](json* s) { (*s)["parameters"][0]["lower"] = 9e9; }},
      {"records[0].csv", [](json* s) { (*s)["records"][0]["csv"] = "/nonexistent/drive.csv"; }},
      {"outputs[0].target", [](json* s) { (*s)["outputs"][0]["target"] = "seat_acc"; }},
      {"domain", [](json* s) { (*s)["domain"] = "wavelet"; }},
  };
  for (const auto& [field, spoil] : cases) {
    const std::string path = SpoiledSpec("identify-bad", spoil);
    absl::StatusOr<testing::CommandResult> r = testing::RunSprung({"identify", path, "--quiet"});
    std::filesystem::remove(path);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->exit.code, 2) << field << ": " << r->stderr_text;
    EXPECT_THAT(r->stderr_text, HasSubstr(field));
    EXPECT_TRUE(r->stdout_text.empty()) << r->stdout_text;
  }
}

}  // namespace
}  // namespace sprung
