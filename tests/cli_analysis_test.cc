// The real `sprung` binary's offline analyses: `doe analyze` on ref. 003's Table 3,
// `doe design`, `topsis` on a small matrix, and their usage errors. No server involved.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "absl/strings/str_format.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

using ::testing::HasSubstr;

testing::CommandResult Sprung(const std::vector<std::string>& args) {
  absl::StatusOr<testing::CommandResult> result = testing::RunSprung(args);
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? *result : testing::CommandResult{};
}

nlohmann::json ParseJson(const testing::CommandResult& result) {
  nlohmann::json json = nlohmann::json::parse(result.stdout_text, nullptr, false);
  EXPECT_FALSE(json.is_discarded()) << "not JSON:\n" << result.stdout_text;
  return json;
}

std::string Seed003Csv() {
  return testing::SourceDir().value() + "/coordinator/analysis/testdata/seed003_table3.csv";
}

// A file in the test's temporary directory, removed by the destructor.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

const std::vector<std::string> kPaperModel = {"--terms", "K,C,M,K*M,C*M,K*C*M"};

TEST(CliDoeAnalyze, Seed003JsonHasTheEffectsOfThePrintedRuns) {
  std::vector<std::string> args = {"doe",       "analyze", Seed003Csv(), "--response", "RC",
                                   "--factors", "K,C,M",   "--block",    "Block",      "--json"};
  args.insert(args.end(), kPaperModel.begin(), kPaperModel.end());
  const testing::CommandResult result = Sprung(args);
  ASSERT_EQ(result.exit.code, 0) << result.exit.ToString() << "\n" << result.stderr_text;
  const nlohmann::json json = ParseJson(result);
  // Differences of means of the printed runs (coordinator/analysis/doe_seed003_test.cc has
  // the derivation): the paper's Minitab prints K -0.10375, C 0.41250, M 0.13750, ...
  const std::map<std::string, double> effects = {{"K", -0.10375},  {"C", 0.41375},
                                                 {"M", 0.13625},   {"K*M", -0.15375},
                                                 {"C*M", 0.14875}, {"K*C*M", -0.17625}};
  ASSERT_EQ(json["coefficients"].size(), 8u) << json["coefficients"].dump(2);
  EXPECT_EQ(json["coefficients"][0]["term"], "Constant");
  EXPECT_TRUE(json["coefficients"][0]["effect"].is_null());
  EXPECT_NEAR(json["coefficients"][1]["coef"].get<double>(), -0.064375, 1e-12);  // Block
  for (const nlohmann::json& c : json["coefficients"]) {
    auto it = effects.find(c["term"].get<std::string>());
    if (it == effects.end()) continue;
    ASSERT_TRUE(c["effect"].is_number()) << c.dump();
    EXPECT_NEAR(c["effect"].get<double>(), it->second, 1e-12) << it->first;
    EXPECT_TRUE(c["p"].is_number()) << c.dump();
  }
  EXPECT_EQ(json["summary"]["df_error"], 8);
  EXPECT_NEAR(json["summary"]["r_squared"].get<double>(), 0.8742, 0.005);
  EXPECT_EQ(json["pareto"]["terms"][0], "C");
  EXPECT_EQ(json["anova"].back()["source"], "Total");
  EXPECT_EQ(json["runs"].size(), 16u);
}

TEST(CliDoeAnalyze, TablePrintsMinitabStyleSections) {
  std::vector<std::string> args = {"doe",   "analyze",    Seed003Csv(), "--response",
                                   "RC",    "--factors",  "K,C,M",      "--block",
                                   "Block", "--optimize", "min"};
  args.insert(args.end(), kPaperModel.begin(), kPaperModel.end());
  const testing::CommandResult result = Sprung(args);
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  EXPECT_THAT(result.stdout_text, HasSubstr("Estimated Effects and Coefficients for RC"));
  EXPECT_THAT(result.stdout_text, HasSubstr("Analysis of Variance for RC"));
  EXPECT_THAT(result.stdout_text, HasSubstr("R-Sq = 87.53%"));
  EXPECT_THAT(result.stdout_text, HasSubstr("Response optimiser"));
}

TEST(CliDoeAnalyze, UnknownResponseIsAUsageErrorNamingTheFlag) {
  const testing::CommandResult result =
      Sprung({"doe", "analyze", Seed003Csv(), "--response", "rms"});
  EXPECT_EQ(result.exit.code, 2) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("--response"));
  EXPECT_THAT(result.stderr_text, HasSubstr("rms"));
}

TEST(CliDoeAnalyze, MissingFileIsAFailure) {
  const testing::CommandResult result =
      Sprung({"doe", "analyze", "/nonexistent/runs.csv", "--response", "RC"});
  EXPECT_EQ(result.exit.code, 1) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("/nonexistent/runs.csv"));
}

TEST(CliDoeDesign, CsvHasOneRowPerRunOfTheReplicatedFactorial) {
  const testing::CommandResult result =
      Sprung({"doe", "design", "--factor", "K:18000:26000", "--factor", "C:418:673", "--factor",
              "M:41:81", "--replicates", "2", "--blocks", "2", "--seed", "7", "--csv"});
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  std::vector<std::string> lines;
  std::istringstream in(result.stdout_text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 17u) << result.stdout_text;
  EXPECT_EQ(lines[0], "RunOrder,StdOrder,Replicate,Block,K,C,M");
  EXPECT_THAT(lines[1], ::testing::StartsWith("1,"));
  EXPECT_THAT(lines[16], ::testing::StartsWith("16,"));
}

TEST(CliDoeDesign, BadFactorIsAUsageErrorNamingIt) {
  const testing::CommandResult result = Sprung({"doe", "design", "--factor", "K:low:26000"});
  EXPECT_EQ(result.exit.code, 2);
  EXPECT_THAT(result.stderr_text, HasSubstr("--factor K:low:26000"));
}

// The 3 x 3 of coordinator/analysis/topsis_test.cc: closeness 0.7924, 0.6287, 0.2774.
const char kMatrix[] = "design,a,b,c\nx,3,1,2\ny,4,2,1\nz,0,2,2\n";

TEST(CliTopsis, JsonRanksTheHandWorkedMatrix) {
  TempFile matrix("topsis.csv", kMatrix);
  const testing::CommandResult result =
      Sprung({"topsis", matrix.path(), "--criteria", "a:benefit", "--criteria", "b:cost",
              "--criteria", "c:benefit", "--json"});
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  const nlohmann::json json = ParseJson(result);
  EXPECT_EQ(json["weighting"], "equal");
  EXPECT_EQ(json["order"], nlohmann::json({"x", "y", "z"}));
  const double d_plus = 0.2 / 3, d_minus = std::sqrt(0.36 + 2.0 / 9) / 3;
  EXPECT_NEAR(json["alternatives"][0]["closeness"].get<double>(), d_minus / (d_plus + d_minus),
              1e-15);
  EXPECT_EQ(json["alternatives"][2]["rank"], 3);
}

TEST(CliTopsis, AhpWeightsFromAFileWithFractions) {
  TempFile matrix("topsis-ahp.csv", kMatrix);
  TempFile pairwise("ahp.csv", ",a,b,c\na,1,3,5\nb,1/3,1,3\nc,1/5,1/3,1\n");
  const testing::CommandResult result =
      Sprung({"topsis", matrix.path(), "--criteria", "a:benefit", "--criteria", "b:cost",
              "--criteria", "c:benefit", "--weights", "ahp:" + pairwise.path(), "--json"});
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  const nlohmann::json json = ParseJson(result);
  EXPECT_NEAR(json["ahp"]["consistency_ratio"].get<double>(), 0.0332, 5e-5);
  EXPECT_NEAR(json["criteria"][0]["weight"].get<double>(), 0.6370, 5e-5);
}

TEST(CliTopsis, UnknownCriterionIsAUsageErrorNamingIt) {
  TempFile matrix("topsis-bad.csv", kMatrix);
  const testing::CommandResult result = Sprung({"topsis", matrix.path(), "--criteria", "d:cost"});
  EXPECT_EQ(result.exit.code, 2);
  EXPECT_THAT(result.stderr_text, HasSubstr("--criteria d"));
  // The criterion columns are listed (the first column names the alternatives).
  EXPECT_THAT(result.stderr_text, HasSubstr("(known: a, b, c)"));
  const testing::CommandResult near = Sprung({"topsis", matrix.path(), "--criteria", "A:cost"});
  EXPECT_THAT(near.stderr_text, HasSubstr("did you mean 'a'?"));
}

// A three-point stiffness sweep at a held damping, in-process; its CSV is a TOPSIS matrix.
TEST(CliSweep, CsvHasOneRowPerCandidateAndFeedsTopsis) {
  const testing::CommandResult result =
      Sprung({"sweep", "--model", "quarter_car", "--excitation", "iso8608", "--road-class", "C",
              "--duration", "1", "--rate", "200", "--metric", "body_acc:rms", "--vary",
              "ks:20000:40000:10000,cs=1000", "--csv"});
  ASSERT_EQ(result.exit.code, 0) << result.exit.ToString() << "\n" << result.stderr_text;
  std::vector<std::string> lines;
  std::istringstream in(result.stdout_text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u) << result.stdout_text;
  EXPECT_THAT(lines[0], ::testing::StartsWith("candidate,parameter,value,"));
  EXPECT_THAT(lines[1], ::testing::StartsWith("ks=20000,ks,20000,"));
  const std::string metric = lines[0].substr(lines[0].rfind(',') + 1);
  TempFile matrix("sweep.csv", result.stdout_text);
  const testing::CommandResult ranked =
      Sprung({"topsis", matrix.path(), "--criteria", metric + ":cost", "--json"});
  ASSERT_EQ(ranked.exit.code, 0) << ranked.stderr_text;
  EXPECT_EQ(ParseJson(ranked)["alternatives"].size(), 3u);
}

// A swept value the model refuses is INVALID in the JSON, as simulate prints it, not FAILED;
// the run exits 1 and the other candidates are still there.
TEST(CliSweep, ARefusedValueIsInvalidAndTheOthersAreEvaluated) {
  const testing::CommandResult result =
      Sprung({"sweep", "--model", "quarter_car", "--excitation", "iso8608", "--road-class", "C",
              "--duration", "1", "--rate", "200", "--vary", "ks:-10000:10000:n3", "--json",
              "--quiet"});
  EXPECT_EQ(result.exit.code, 1) << result.stderr_text;
  const nlohmann::json candidates = ParseJson(result)["candidates"];
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_EQ(candidates[0]["status"], "INVALID");
  EXPECT_THAT(candidates[0]["message"].get<std::string>(), HasSubstr("ks"));
  EXPECT_EQ(candidates[2]["status"], "OK");
}

TEST(CliSweep, BadVaryIsAUsageErrorNamingIt) {
  const testing::CommandResult result =
      Sprung({"sweep", "--model", "quarter_car", "--vary", "ks:1:2"});
  EXPECT_EQ(result.exit.code, 2);
  EXPECT_THAT(result.stderr_text, HasSubstr("--vary ks:1:2"));
}

// A 10 s record at 1 kHz: az a 4 Hz sine of amplitude 1 m/s^2, ax a 2 Hz sine of 0.5.
std::string SineRecord() {
  std::string text = "t,az,ax\n";
  for (int k = 0; k < 10000; ++k) {
    const double t = k / 1000.0;
    text += absl::StrFormat("%.3f,%.12f,%.12f\n", t, std::sin(2 * M_PI * 4 * t),
                            0.5 * std::sin(2 * M_PI * 2 * t));
  }
  return text;
}

TEST(CliMetrics, AMeasuredSineGivesTheIso2631ClosedFormsThroughWk) {
  TempFile csv("metrics_sine.csv", SineRecord());
  const testing::CommandResult result =
      Sprung({"metrics", csv.path(), "--column", "az", "--weighting", "wk", "--json"});
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  const nlohmann::json az = ParseJson(result)["columns"]["az"];
  // |Wk(4 Hz)| = 0.967 (ISO 2631-1 table): a_w = A |Wk| / sqrt(2), VDV = (3/8 (A|Wk|)^4 T)^(1/4)
  // for a stationary sine; the filter's start-up costs a fraction of a percent.
  const double gain = 0.967;
  EXPECT_NEAR(az["rms"].get<double>(), 1 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(az["weighted_rms"].get<double>(), gain / std::sqrt(2.0), 0.01 * gain);
  EXPECT_NEAR(az["vdv"].get<double>(), gain * std::pow(0.375 * 10.0, 0.25), 0.01 * gain);
  EXPECT_NEAR(az["crest_factor"].get<double>(), std::sqrt(2.0), 0.05);
  EXPECT_EQ(az["comfort"][0], "fairly uncomfortable");
}

TEST(CliMetrics, TotalValueCombinesTheAxesWithTheHealthFactors) {
  TempFile csv("metrics_total.csv", SineRecord());
  const testing::CommandResult x = Sprung({"metrics", csv.path(), "--column", "ax",
                                           "--weighting", "wd", "--json"});
  const testing::CommandResult z = Sprung({"metrics", csv.path(), "--column", "az",
                                           "--weighting", "wk", "--json"});
  const testing::CommandResult total =
      Sprung({"metrics", csv.path(), "--total", "ax,ax,az", "--json"});
  ASSERT_EQ(x.exit.code, 0) << x.stderr_text;
  ASSERT_EQ(z.exit.code, 0) << z.stderr_text;
  ASSERT_EQ(total.exit.code, 0) << total.stderr_text;
  // a_v = sqrt((1.4 a_xw)^2 + (1.4 a_yw)^2 + a_zw^2), Wd on x and y, Wk on z (health factors).
  const double axw = ParseJson(x)["columns"]["ax"]["weighted_rms"].get<double>();
  const double azw = ParseJson(z)["columns"]["az"]["weighted_rms"].get<double>();
  const double expected = std::sqrt(2 * (1.4 * axw) * (1.4 * axw) + azw * azw);
  EXPECT_NEAR(ParseJson(total)["total_value"]["value"].get<double>(), expected, 1e-9 * expected);
}

TEST(CliMetrics, ANonUniformTimeColumnIsAUsageErrorAskingForRate) {
  TempFile csv("metrics_ragged.csv", "t,az\n0,0\n0.001,1\n0.005,0\n0.006,1\n");
  const testing::CommandResult result = Sprung({"metrics", csv.path()});
  EXPECT_EQ(result.exit.code, 2);
  EXPECT_NE(result.stderr_text.find("--rate"), std::string::npos) << result.stderr_text;
}

}  // namespace
}  // namespace sprung
