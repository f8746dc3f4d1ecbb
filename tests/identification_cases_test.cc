// Issue 16's proof on data never tuned to: the twelve records of
// examples/data/identification-cases (an independent scipy DOP853 solver, a road of its own per
// case, 2 % noise; truths in truth.json), each run through the real `sprung identify` with the
// one spec template and the default library and budget. Shorter than the bench's table
// (bench/identification/run-cases, docs/identification.md): the records are cut at 7 s, fit
// 1-5 s, validation 5-7 s. Every case with an effect the library has must name it, recover ks
// and cs within 5 % and end within 1.5 x the noise floor; the controls must get nothing; the
// two records whose effect the library lacks must be reported as structure that remains.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

using nlohmann::json;

struct Case {
  std::string name;
  // The library effects that name it (any one set, sorted); empty: a control or out of library.
  std::vector<std::vector<std::string>> named;
  bool in_library = true;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string CasesDir() {
  return testing::SourceDir().value() + "/examples/data/identification-cases";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the one occurrence of `from` in *text.
void ReplaceOnce(std::string* text, const std::string& from, const std::string& to) {
  const std::size_t at = text->find(from);
  ASSERT_NE(at, std::string::npos) << "the template has no '" << from << "'";
  text->replace(at, from.size(), to);
}

// The template with the case's record (absolute path) and the shorter windows.
std::string Spec(const std::string& name) {
  std::string text = ReadFile(CasesDir() + "/spec-template.yaml");
  ReplaceOnce(&text, "name: CASE", "name: " + name);
  ReplaceOnce(&text, "csv: CASE.csv", "csv: " + CasesDir() + "/" + name + ".csv\n    t_max: 7");
  ReplaceOnce(&text, "fit: {record: drive, t_start: 1, t_end: 7}",
              "fit: {record: drive, t_start: 1, t_end: 5}");
  ReplaceOnce(&text, "validation: {record: drive, t_start: 7}",
              "validation: {record: drive, t_start: 5}");
  const std::string path = (std::filesystem::temp_directory_path() /
                            (name + "-" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

double Parameter(const json& step, const std::string& name) {
  for (const json& p : step["parameters"]) {
    if (p["name"] == name) return p["value"].get<double>();
  }
  ADD_FAILURE() << "no parameter " << name;
  return 0.0;
}

class IdentificationCases : public ::testing::TestWithParam<Case> {};

TEST_P(IdentificationCases, TheEffectIsNamedTheBaseWithin5PercentAndWhatRemainsIsSaid) {
  const Case& c = GetParam();
  const json truth = json::parse(ReadFile(CasesDir() + "/truth.json"));
  const json& t = truth["cases"][c.name];
  const double ks = t["parameters"]["ks"].get<double>(), cs = t["parameters"]["cs"].get<double>();
  const std::string spec = Spec(c.name);
  absl::StatusOr<testing::CommandResult> run =
      testing::RunSprung({"identify", spec, "--json", "--quiet"}, absl::Minutes(10));
  std::filesystem::remove(spec);
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_EQ(run->exit.code, 0) << run->stderr_text;
  const json r = json::parse(run->stdout_text, nullptr, false);
  ASSERT_TRUE(r.is_object()) << run->stdout_text.substr(0, 300);
  std::vector<std::string> effects = r["effects"].get<std::vector<std::string>>();
  std::sort(effects.begin(), effects.end());
  const json named = effects;
  const json& last = r["steps"].back();
  const json& structure = r["structure"];
  std::printf("%s: effects [%s], ks %.0f (%+.1f %%), cs %.0f (%+.1f %%), validation %.4f, "
              "floor %.4f, %d evaluations\n  %s\n",
              c.name.c_str(), named.dump().c_str(), Parameter(last, "ks"),
              100 * (Parameter(last, "ks") / ks - 1), Parameter(last, "cs"),
              100 * (Parameter(last, "cs") / cs - 1), r["final_validation_error"].get<double>(),
              structure["noise_floor"].is_number() ? structure["noise_floor"].get<double>() : 0.0,
              r["evaluations"].get<int>(), structure["summary"].get<std::string>().c_str());
  if (!c.in_library) {
    EXPECT_TRUE(structure["remains"].get<bool>()) << structure.dump();
    EXPECT_EQ(structure["summary"].get<std::string>().rfind("structure remains", 0), 0u);
    return;
  }
  if (c.named.empty()) {
    EXPECT_TRUE(effects.empty()) << named.dump();
  } else {
    EXPECT_NE(std::find(c.named.begin(), c.named.end(), effects), c.named.end())
        << named.dump();
  }
  EXPECT_NEAR(Parameter(last, "ks"), ks, 0.05 * ks);
  EXPECT_NEAR(Parameter(last, "cs"), cs, 0.05 * cs);
  ASSERT_TRUE(structure["noise_estimated"].get<bool>());
  EXPECT_LE(structure["ratio"].get<double>(), 1.5) << structure["summary"];
  EXPECT_FALSE(structure["remains"].get<bool>()) << structure["summary"];
}

INSTANTIATE_TEST_SUITE_P(
    ScipyRecords, IdentificationCases,
    ::testing::Values(
        Case{"two_sided_stops", {{"travel_stops"}, {"bump_stop", "rebound_stop"}}},
        Case{"rebound_stop", {{"rebound_stop"}}}, Case{"free_play", {{"free_play"}}},
        Case{"air_spring", {{"air_spring"}}}, Case{"hysteresis", {{"bouc_wen"}}},
        Case{"digressive", {{"digressive_damping"}}}, Case{"friction", {{"coulomb_friction"}}},
        Case{"cubic", {{"cubic_stiffness"}}}, Case{"control_a", {}}, Case{"control_b", {}},
        Case{"out_of_library_xv", {}, false}, Case{"out_of_library_absorber", {}, false}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace sprung
