// The real `sprung` binary: simulate, evaluate through a real worker, models, usage errors.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/sprung_cli.h"
#include "tests/support/worker_process.h"

namespace sprung {
namespace {

using ::testing::HasSubstr;

// Runs `sprung args...` with SPRUNG_WORKER unset so the environment never picks a worker.
testing::CommandResult Sprung(const std::vector<std::string>& args) {
  absl::StatusOr<testing::CommandResult> result = testing::RunSprung(args);
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? *result : testing::CommandResult{};
}

// The quarter car on 2 s of class C road: the same load case in every test below.
const std::vector<std::string> kRoadFlags = {
    "--model",    "quarter_car", "--excitation", "iso8608", "--road-class", "C",
    "--duration", "2",           "--rate",       "500",     "--speed",      "20"};

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

nlohmann::json ParseJson(const testing::CommandResult& result) {
  nlohmann::json json = nlohmann::json::parse(result.stdout_text, nullptr, false);
  EXPECT_FALSE(json.is_discarded()) << "not JSON:\n" << result.stdout_text;
  return json;
}

TEST(CliSimulate, JsonOutputHoldsTheRequestedMetricAsANumber) {
  const testing::CommandResult result =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--metric", "body_acc:rms", "--json"})));
  ASSERT_EQ(result.exit.code, 0) << result.exit.ToString() << "\n" << result.stderr_text;
  const nlohmann::json json = ParseJson(result);
  ASSERT_EQ(json["evaluations"].size(), 1u) << json.dump(2);
  const nlohmann::json& evaluation = json["evaluations"][0];
  EXPECT_EQ(evaluation["status"], "OK");
  ASSERT_EQ(evaluation["metrics"].size(), 1u) << json.dump(2);
  const auto metric = evaluation["metrics"].begin();
  EXPECT_THAT(metric.key(), HasSubstr("body_acc"));
  ASSERT_TRUE(metric.value().is_number()) << json.dump(2);
  EXPECT_GT(metric.value().get<double>(), 0.0);
}

TEST(CliSimulate, DefaultMetricsAreTheRmsOfEveryOutput) {
  const testing::CommandResult result =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--json"})));
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  const nlohmann::json metrics = ParseJson(result)["evaluations"][0]["metrics"];
  EXPECT_GE(metrics.size(), 3u) << metrics.dump(2);
  for (const auto& [name, value] : metrics.items()) EXPECT_THAT(name, HasSubstr("rms"));
}

TEST(CliSimulate, NonNumericSetIsAUsageErrorNamingTheParameter) {
  const testing::CommandResult result =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--set", "ks=stiff"})));
  EXPECT_EQ(result.exit.code, 2) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("ks"));
}

TEST(CliSimulate, NegativeMassFailsNamingTheParameter) {
  const testing::CommandResult result =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--set", "ms=-5", "--json"})));
  EXPECT_EQ(result.exit.code, 1) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("ms"));
  EXPECT_EQ(ParseJson(result)["evaluations"][0]["status"], "INVALID");
}

TEST(CliSimulate, MissingModelIsAUsageError) {
  const testing::CommandResult result = Sprung({"simulate", "--excitation", "step"});
  EXPECT_EQ(result.exit.code, 2) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("--model"));
}

TEST(CliSimulate, YamlScenarioFileGivesTheSameNumbersAsFlags) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sprung-cli-test-" + std::to_string(getpid()) + ".yaml"))
                               .string();
  {
    std::ofstream out(path);
    out << "name: iso8608\nduration: 2\nsample_rate: 500\nspeed: 20\n"
           "excitation:\n  type: iso8608\n  road_class: C\n";
  }
  const testing::CommandResult from_file =
      Sprung({"simulate", "--model", "quarter_car", "--scenario", path, "--metric", "body_acc:rms",
              "--json"});
  std::filesystem::remove(path);
  const testing::CommandResult from_flags =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--metric", "body_acc:rms", "--json"})));
  ASSERT_EQ(from_file.exit.code, 0) << from_file.stderr_text;
  ASSERT_EQ(from_flags.exit.code, 0) << from_flags.stderr_text;
  EXPECT_EQ(ParseJson(from_file)["evaluations"][0]["metrics"],
            ParseJson(from_flags)["evaluations"][0]["metrics"]);
}

// Progress counts simulations, one per candidate and scenario: one candidate on three roads
// is three runs. With --json the progress is JSON lines on stderr, the last a "done" event.
TEST(CliSimulate, JsonProgressOnStderrCountsEveryScenarioOfACandidate) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sprung-cli-roads-" + std::to_string(getpid()) + ".yaml"))
                               .string();
  {
    std::ofstream out(path);
    out << "model: {topology: quarter_car}\nscenarios:\n";
    for (const char* road : {"A", "B", "C"}) {
      out << "  - {name: road_" << road << ", duration: 1, sample_rate: 200, speed: 20, "
          << "excitation: {type: iso8608, road_class: " << road << "}}\n";
    }
  }
  const testing::CommandResult result = Sprung({"simulate", "--scenario", path, "--json"});
  std::filesystem::remove(path);
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  EXPECT_EQ(ParseJson(result)["evaluations"].size(), 1u);
  std::vector<nlohmann::json> events;
  std::istringstream lines(result.stderr_text);
  for (std::string line; std::getline(lines, line);) {
    events.push_back(nlohmann::json::parse(line, nullptr, false));
    ASSERT_FALSE(events.back().is_discarded()) << "not a JSON line: " << line;
  }
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front()["event"], "progress");
  EXPECT_EQ(events.front()["total"], 3);
  EXPECT_EQ(events.front()["unit"], "runs");
  EXPECT_EQ(events.back()["event"], "done");
  EXPECT_EQ(events.back()["done"], 3);
  // --quiet: nothing on stderr.
  const testing::CommandResult quiet =
      Sprung(Concat({"simulate", "--quiet"}, Concat(kRoadFlags, {"--json"})));
  ASSERT_EQ(quiet.exit.code, 0);
  EXPECT_EQ(quiet.stderr_text, "");
}

TEST(CliSimulate, ScenarioFileTypoIsAUsageErrorNamingTheField) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sprung-cli-typo-" + std::to_string(getpid()) + ".yaml"))
                               .string();
  { std::ofstream(path) << "duration: 2\nsample_rat: 500\n"; }
  const testing::CommandResult result =
      Sprung({"simulate", "--model", "quarter_car", "--scenario", path});
  std::filesystem::remove(path);
  EXPECT_EQ(result.exit.code, 2) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("sample_rat"));
}

TEST(CliSimulate, OutputCsvHasATimeColumnAndOneColumnPerSeries) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sprung-cli-series-" + std::to_string(getpid()) + ".csv"))
                               .string();
  const testing::CommandResult result =
      Sprung(Concat({"simulate"}, Concat(kRoadFlags, {"--series", "body_acc", "--series",
                                                      "susp_travel", "--output-csv", path})));
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  std::ifstream in(path);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::size_t rows = first.empty() ? 0 : 1;
  for (std::string line; std::getline(in, line);) ++rows;
  std::filesystem::remove(path);
  EXPECT_EQ(header, "time,body_acc,susp_travel");
  EXPECT_EQ(first.rfind("0,", 0), 0u) << first;  // the first sample is at t = 0
  EXPECT_GE(rows, 1000u);                        // 2 s at 500 Hz
}

TEST(CliModels, JsonIsTheCatalogueWithQuarterCar) {
  const testing::CommandResult result = Sprung({"models", "--json"});
  ASSERT_EQ(result.exit.code, 0) << result.stderr_text;
  const nlohmann::json catalogue = ParseJson(result);
  std::vector<std::string> names;
  for (const auto& model : catalogue["models"]) names.push_back(model["name"]);
  EXPECT_THAT(names, ::testing::IsSupersetOf({"quarter_car", "half_car"}));
}

TEST(CliEvaluate, RealWorkerGivesTheSameNumbersAsSimulate) {
  absl::StatusOr<std::unique_ptr<testing::WorkerProcess>> worker =
      testing::WorkerProcess::Start({});
  ASSERT_TRUE(worker.ok()) << "cannot start sprung-worker: " << worker.status();
  const std::vector<std::string> request =
      Concat(kRoadFlags, {"--set", "ks=25000", "--set", "cs=1800", "--json"});
  const testing::CommandResult remote =
      Sprung(Concat({"evaluate", "--worker", (*worker)->address()}, request));
  const testing::CommandResult local = Sprung(Concat({"simulate"}, request));
  ASSERT_EQ(remote.exit.code, 0) << remote.stderr_text;
  ASSERT_EQ(local.exit.code, 0) << local.stderr_text;
  const nlohmann::json remote_json = ParseJson(remote);
  const nlohmann::json local_json = ParseJson(local);
  EXPECT_EQ(remote_json["worker"], (*worker)->address());
  EXPECT_EQ(local_json["worker"], "local");
  const nlohmann::json& remote_metrics = remote_json["evaluations"][0]["metrics"];
  const nlohmann::json& local_metrics = local_json["evaluations"][0]["metrics"];
  ASSERT_EQ(remote_metrics.size(), local_metrics.size());
  ASSERT_FALSE(local_metrics.empty());
  for (const auto& [name, value] : local_metrics.items()) {
    ASSERT_TRUE(remote_metrics.contains(name)) << name;
    EXPECT_DOUBLE_EQ(remote_metrics[name].get<double>(), value.get<double>()) << name;
  }
}

TEST(CliEvaluate, UnreachableWorkerFailsWithExitCodeOne) {
  const testing::CommandResult result =
      Sprung(Concat({"evaluate", "--worker", "127.0.0.1:1", "--deadline", "5"}, kRoadFlags));
  EXPECT_EQ(result.exit.code, 1) << result.exit.ToString();
  EXPECT_THAT(result.stderr_text, HasSubstr("127.0.0.1:1"));
}

// --version on the three binaries: one line naming the program, the project version, the
// commit the build came from and the build type; the same commit and version in all three.
TEST(Versions, EveryBinaryPrintsItsVersionCommitAndBuildTypeAndTheyAgree) {
  const std::regex line(R"(^(sprung|sprung-worker|sprung-coordinator) ([0-9]+\.[0-9]+\.[0-9]+) )"
                        R"(\(commit ([0-9a-f]{12}(-dirty)?|unknown), ([A-Za-z]+)\)\n$)");
  std::set<std::string> builds;
  for (const char* binary : {"cli/sprung", "worker/sprung-worker",
                             "coordinator/sprung-coordinator"}) {
    absl::StatusOr<std::string> printed = testing::VersionOutput(binary);
    ASSERT_TRUE(printed.ok()) << printed.status();
    std::smatch m;
    ASSERT_TRUE(std::regex_match(*printed, m, line)) << binary << ": " << *printed;
    EXPECT_EQ(std::string(binary).substr(std::string(binary).find('/') + 1), m[1].str());
    builds.insert(m[2].str() + " " + m[3].str() + " " + m[5].str());
  }
  EXPECT_EQ(builds.size(), 1u) << "the binaries disagree about their build";
}

// A running worker says which build it is in its ListModels answer, as its --version does.
TEST(Versions, AWorkerReportsItsBuildInListModels) {
  absl::StatusOr<std::unique_ptr<testing::WorkerProcess>> worker =
      testing::WorkerProcess::Start({});
  ASSERT_TRUE(worker.ok()) << "cannot start sprung-worker: " << worker.status();
  absl::StatusOr<std::string> version = testing::VersionOutput("worker/sprung-worker");
  ASSERT_TRUE(version.ok()) << version.status();

  const testing::CommandResult listing = Sprung({"models", "--worker", (*worker)->address()});
  ASSERT_EQ(listing.exit.code, 0) << listing.stderr_text;
  EXPECT_EQ(listing.stdout_text.substr(0, listing.stdout_text.find('\n') + 1),
            absl::StrCat("worker ", (*worker)->address(), ": ", *version));
  const testing::CommandResult json = Sprung({"models", "--worker", (*worker)->address(), "--json"});
  ASSERT_EQ(json.exit.code, 0) << json.stderr_text;
  EXPECT_EQ(ParseJson(json)["build"]["program"], "sprung-worker");
  // The CLI's own catalogue has no worker build to report.
  EXPECT_FALSE(ParseJson(Sprung({"models", "--json"})).contains("build"));
}

}  // namespace
}  // namespace sprung
