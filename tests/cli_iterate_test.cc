// The real `sprung iterate` binary offline on the example spec: the road under a ref. 004
// quarter car, reconstructed from the body acceleration an independent simulator
// (examples/data/quarter-car-body-acc.py, numpy RK4) computed for a known 1-12 Hz road. The
// response error must fall at every iteration and end below 2 %; the reconstructed road must
// match the script's road within 2 % in the correction band; bad specs are usage errors
// naming the field.
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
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

// The example's correction band (f_low, f_high) and sample rate.
constexpr double kFLow = 0.8, kFHigh = 15.0, kRate = 100.0;

std::string Source(const std::string& relative) { return testing::SourceDir().value() + "/" + relative; }

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid())))
      .string();
}

// Columns of a plain numeric CSV with a header line, by name.
std::map<std::string, std::vector<double>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    for (std::size_t c = 0; c < names.size() && std::getline(row, field, ','); ++c) {
      columns[names[c]].push_back(std::stod(field));
    }
  }
  return columns;
}

// RMS of x band-passed to [f_low, f_high] by an ideal filter on its DFT (Parseval over the
// bins in the band).
double BandRms(const std::vector<double>& x, double rate, double f_low, double f_high) {
  const std::size_t n = x.size();
  double power = 0.0;
  for (std::size_t b = 0; b <= n / 2; ++b) {
    const double f = static_cast<double>(b) * rate / static_cast<double>(n);
    if (f < f_low || f > f_high) continue;
    std::complex<double> sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      sum += x[k] * std::polar(1.0, -2.0 * M_PI * static_cast<double>((b * k) % n) /
                                        static_cast<double>(n));
    }
    power += (b == 0 || 2 * b == n ? 1.0 : 2.0) * std::norm(sum);
  }
  return std::sqrt(power) / static_cast<double>(n);
}

TEST(CliIterate, ReconstructsTheRoadOfTheIndependentRecordWithin2PercentInTheBand) {
  const std::string csv = TempPath("iterate-road.csv");
  absl::StatusOr<testing::CommandResult> r = testing::RunSprung(
      {"iterate", Source("examples/iterate-quarter-car.yaml"), "--json", "--quiet", "--csv", csv});
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->exit.code, 0) << r->stderr_text;
  EXPECT_TRUE(r->stderr_text.empty()) << r->stderr_text;  // --quiet
  const json out = json::parse(r->stdout_text, nullptr, false);
  ASSERT_TRUE(out.is_object()) << r->stdout_text.substr(0, 300);
  EXPECT_EQ(out["inputs"], json::array({"road"}));
  EXPECT_DOUBLE_EQ(out["sample_rate"].get<double>(), kRate);
  const json& steps = out["steps"];
  ASSERT_EQ(steps.size(), 9u);  // iteration 0 (zero input) and the spec's 8
  EXPECT_DOUBLE_EQ(steps[0]["error"].get<double>(), 1.0);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i]["iteration"].get<int>(), static_cast<int>(i));
    EXPECT_DOUBLE_EQ(steps[i]["output_errors"]["body_acc"].get<double>(),
                     steps[i]["error"].get<double>());  // one output: its error is the error
    if (i > 0) {
      EXPECT_LT(steps[i]["error"].get<double>(), steps[i - 1]["error"].get<double>())
          << "iteration " << i;
    }
  }
  const double final_error = steps.back()["error"].get<double>();
  EXPECT_LT(final_error, 0.02);

  const std::map<std::string, std::vector<double>> reconstructed = ReadCsv(csv);
  std::filesystem::remove(csv);
  const std::map<std::string, std::vector<double>> record =
      ReadCsv(Source("examples/data/quarter-car-body-acc.csv"));
  ASSERT_EQ(reconstructed.size(), 2u);  // time, road
  const std::vector<double>& road = record.at("road");
  const std::vector<double>& estimate = reconstructed.at("road");
  ASSERT_EQ(estimate.size(), road.size());
  const std::vector<double>& time = reconstructed.at("time");
  EXPECT_NEAR(time.back(), record.at("t").back(), 1e-9);
  std::vector<double> difference(road.size());
  for (std::size_t k = 0; k < road.size(); ++k) difference[k] = estimate[k] - road[k];
  const double relative =
      BandRms(difference, kRate, kFLow, kFHigh) / BandRms(road, kRate, kFLow, kFHigh);
  EXPECT_LT(relative, 0.02);
  std::printf("error %.4f -> %.4f; road band [%g, %g] Hz: RMS(difference) / RMS(road) = %.4f\n",
              steps[0]["error"].get<double>(), final_error, kFLow, kFHigh, relative);
}

// The example with one change, its CSV path made absolute, written as JSON.
std::string SpoiledSpec(const std::function<void(json*)>& spoil) {
  json spec = {{"name", "spoiled"},
               {"model", {{"topology", "quarter_car"}}},
               {"record",
                {{"csv", Source("examples/data/quarter-car-body-acc.csv")}, {"time_column", "t"}}},
               {"outputs", {{{"column", "body_acc"}, {"target", "body_acc"}}}},
               {"inputs", {"road"}},
               {"iterations", 1}};
  spoil(&spec);
  const std::string path = TempPath("iterate-bad.json");
  std::ofstream(path) << spec.dump();
  return path;
}

TEST(CliIterate, BadSpecsAreUsageErrorsNamingTheField) {
  const std::vector<std::pair<std::string, std::function<void(json*)>>> cases = {
      {"inputs[0]", [](json* s) { (*s)["inputs"][0] = "kerb"; }},
      {"record.csv", [](json* s) { (*s)["record"]["csv"] = "/nonexistent/drive.csv"; }},
      {"outputs[0].column", [](json* s) { (*s)["outputs"][0]["column"] = "seat_acc"; }},
      {"iterashuns", [](json* s) { (*s)["iterashuns"] = 3; }},
  };
  // The unspoiled spec runs, so each failure below is the spoiled field's.
  const std::string good = SpoiledSpec([](json*) {});
  absl::StatusOr<testing::CommandResult> ok = testing::RunSprung({"iterate", good, "--quiet"});
  std::filesystem::remove(good);
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->exit.code, 0) << ok->stderr_text;
  for (const auto& [field, spoil] : cases) {
    const std::string path = SpoiledSpec(spoil);
    absl::StatusOr<testing::CommandResult> r = testing::RunSprung({"iterate", path, "--quiet"});
    std::filesystem::remove(path);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->exit.code, 2) << field << ": " << r->stderr_text;
    EXPECT_THAT(r->stderr_text, HasSubstr(field));
    EXPECT_THAT(r->stderr_text, HasSubstr("sprung iterate: "));
    EXPECT_TRUE(r->stdout_text.empty()) << r->stdout_text;
  }
}

}  // namespace
}  // namespace sprung
