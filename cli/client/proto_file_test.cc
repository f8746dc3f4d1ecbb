#include "cli/client/proto_file.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sprung/v1/simulator.pb.h"

namespace sprung::cli {
namespace {

using ::testing::HasSubstr;

TEST(ProtoFile, YamlScalarsBecomeTypedJson) {
  absl::StatusOr<nlohmann::json> json =
      YamlToJson("a: 1\nb: 2.5\nc: true\nd: C\ne: '3'\nf: ~\ng: [1e3, x]\n", "test");
  ASSERT_TRUE(json.ok()) << json.status();
  EXPECT_EQ((*json)["a"], 1);
  EXPECT_EQ((*json)["b"], 2.5);
  EXPECT_EQ((*json)["c"], true);
  EXPECT_EQ((*json)["d"], "C");
  EXPECT_EQ((*json)["e"], "3");  // quoted: the author asked for a string
  EXPECT_TRUE((*json)["f"].is_null());
  EXPECT_EQ((*json)["g"][0], 1000.0);
  EXPECT_EQ((*json)["g"][1], "x");
}

TEST(ProtoFile, YamlScenarioParsesIntoTheMessage) {
  v1::Scenario scenario;
  const absl::Status status = ParseYamlOrJson(
      "name: road\nduration: 10\nsampleRate: 1000\nexcitation:\n  type: iso8608\n"
      "  road_class: C\n  parameters: {seed: 3}\n",
      "scenario.yaml", &scenario);
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_EQ(scenario.name(), "road");
  EXPECT_EQ(scenario.duration(), 10.0);
  EXPECT_EQ(scenario.sample_rate(), 1000.0);
  EXPECT_EQ(scenario.excitation().road_class(), "C");
  EXPECT_EQ(scenario.excitation().parameters().at("seed"), 3.0);
}

TEST(ProtoFile, JsonIsReadByTheSameReader) {
  v1::Metric metric;
  ASSERT_TRUE(ParseYamlOrJson(R"({"output": "body_acc", "kind": "rms"})", "m.json", &metric).ok());
  EXPECT_EQ(metric.output(), "body_acc");
}

TEST(ProtoFile, UnknownFieldIsRefusedNamingIt) {
  v1::Scenario scenario;
  const absl::Status status = ParseYamlOrJson("duraton: 10\n", "typo.yaml", &scenario);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("typo.yaml"));
  EXPECT_THAT(status.message(), HasSubstr("duraton"));
}

TEST(ProtoFile, YamlSyntaxErrorNamesTheLine) {
  v1::Scenario scenario;
  const absl::Status status = ParseYamlOrJson("name: a\n  bad: [\n", "broken.yaml", &scenario);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("broken.yaml:"));
}

TEST(ProtoFile, MissingFileIsNotFoundNamingThePath) {
  v1::Scenario scenario;
  const absl::Status status = ReadMessageFile("/nonexistent/sprung.yaml", &scenario);
  EXPECT_EQ(status.code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(status.message(), HasSubstr("/nonexistent/sprung.yaml"));
}

}  // namespace
}  // namespace sprung::cli

namespace sprung::cli {
namespace {

std::string WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

TEST(ProtoFile, AModelDefinitionFileIsInlinedRelativeToTheSpec) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "proto_file_include";
  std::filesystem::create_directories(dir / "models");
  WriteFile(dir / "models" / "car.yaml", "name: car\nbodies: [{name: b, mass: 1}]\n");
  const std::string spec = WriteFile(dir / "spec.yaml", "model: {definition: models/car.yaml}\n");
  absl::StatusOr<nlohmann::json> json = ReadYamlOrJsonFile(spec);
  ASSERT_TRUE(json.ok()) << json.status();
  EXPECT_EQ((*json)["model"]["definition"]["name"], "car");
  // A missing file is named with the spec that names it.
  const std::string bad = WriteFile(dir / "bad.yaml", "model: {definition: models/none.yaml}\n");
  absl::StatusOr<nlohmann::json> missing = ReadYamlOrJsonFile(bad);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(std::string(missing.status().message()).find("bad.yaml: model.definition: "),
            std::string::npos);
}

// Includes do not nest: a file naming itself is read once, not for ever.
TEST(ProtoFile, ADefinitionFileThatNamesItselfIsReadOnce) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "proto_file_self";
  std::filesystem::create_directories(dir);
  const std::string self = WriteFile(dir / "self.yaml", "model: {definition: self.yaml}\n");
  absl::StatusOr<nlohmann::json> json = ReadYamlOrJsonFile(self);
  ASSERT_TRUE(json.ok()) << json.status();
  EXPECT_EQ((*json)["model"]["definition"]["model"]["definition"], "self.yaml");
}

}  // namespace
}  // namespace sprung::cli
