// Bad input over the wire, beyond tests/study_integration_test.cc's refused specs: oversized
// messages and fields, and names full of SQL, shell and Unicode characters, which must be
// stored and returned byte for byte; unknown elements, roles and parameters, non-finite and
// absurd numbers, malformed series data; malformed YAML and JSON and bad CSV records through
// the CLI. After each refusal the coordinator must still serve, and nothing is stored.
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "cli/client/proto_file.h"
#include "tests/support/binaries.h"
#include "tests/support/health_client.h"
#include "tests/support/sprung_cli.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using testing::StudyCluster;

// ZDT1 with three variables and four generations of eight: done in well under a second.
v1::StudySpec TinyStudy(const std::string& name) { return testing::ZdtStudy(name, 8, 4); }

// The coordinator still answers and still runs a study to the end.
void ExpectHealthy(StudyCluster& c) {
  auto health = testing::CheckHealth(c.coordinator()->address(), "", absl::Seconds(10));
  ASSERT_TRUE(health.ok()) << health.status();
  EXPECT_EQ(*health, "SERVING");
  auto study = c.client().Create(TinyStudy("still healthy"));
  ASSERT_TRUE(study.ok()) << study.status();
  auto done = testing::WaitUntilFinished(c.client(), study->id(), absl::Minutes(1));
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
}

TEST(ReliabilityBadInput, OversizedSpecsAreRefusedAndTheCoordinatorCarriesOn) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;

  // A 10 MB name fits in a message but not in the schema's limit.
  auto long_name = c.client().Create(TinyStudy(std::string(10 << 20, 'n')));
  ASSERT_FALSE(long_name.ok());
  EXPECT_EQ(long_name.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(long_name.status().message()), HasSubstr("name"));
  ExpectHealthy(c);

  // 200,000 variables (about 5 MB) against the limit of 1000.
  v1::StudySpec wide = TinyStudy("wide");
  for (int i = 4; i <= 200'000; ++i) {
    auto* v = wide.add_variables();
    v->set_name("x" + std::to_string(i));
    v->set_upper(1);
  }
  auto too_wide = c.client().Create(wide);
  ASSERT_FALSE(too_wide.ok());
  EXPECT_EQ(too_wide.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(too_wide.status().message()), HasSubstr("variables"));
  ExpectHealthy(c);

  // 80 MB: over the coordinator's 64 MiB message limit, refused before it is parsed.
  auto huge = c.client().Create(TinyStudy(std::string(80 << 20, 'h')));
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.status().code(), absl::StatusCode::kResourceExhausted) << huge.status();
  ExpectHealthy(c);

  // A NUL byte is valid in a protobuf string but not in PostgreSQL text.
  auto nul = c.client().Create(TinyStudy(std::string("before\0after", 12)));
  ASSERT_FALSE(nul.ok());
  EXPECT_EQ(nul.status().code(), absl::StatusCode::kInvalidArgument) << nul.status();

  // Only the healthy probes were stored.
  auto list = c.client().List();
  ASSERT_TRUE(list.ok()) << list.status();
  EXPECT_EQ(list->size(), 3u);
  for (const auto& s : *list) EXPECT_EQ(s.name(), "still healthy");
}

TEST(ReliabilityBadInput, NamesWithSqlShellAndUnicodeCharactersAreStoredVerbatim) {
  auto cluster = StudyCluster::Start({.workers = 1, .coordinator_args = {}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  const std::vector<std::string> names = {
      "'; DROP TABLE studies; --",
      "Robert'); DELETE FROM evaluations WHERE ('1'='1",
      "$(rm -rf /) `reboot` && echo pwned | sh; exit 1",
      "%s%n%x {0} ${HOME} $1 \\x00 \\' \"quoted\"",
      "line one\nline two\r\n\ttabbed",
      "Fahrwerk Dämpfer ÄÖÜß — 日本語 サスペンション 🚗💨",
      "\xe2\x80\xae reversed \xe2\x80\x8b zero width \xef\xbb\xbf bom",
  };
  std::vector<std::string> ids;
  for (const auto& name : names) {
    auto study = c.client().Create(TinyStudy(name));
    ASSERT_TRUE(study.ok()) << name << ": " << study.status();
    EXPECT_EQ(study->name(), name);
    EXPECT_EQ(study->spec().name(), name);
    ids.push_back(study->id());
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    auto done = testing::WaitUntilFinished(c.client(), ids[i], absl::Minutes(1));
    ASSERT_TRUE(done.ok()) << done.status();
    EXPECT_EQ(done->state(), v1::COMPLETED) << names[i] << ": " << done->message();
    EXPECT_EQ(done->name(), names[i]);
  }
  auto list = c.client().List();
  ASSERT_TRUE(list.ok()) << list.status();
  ASSERT_EQ(list->size(), names.size()) << "the studies table lost or gained rows";
  std::vector<std::string> listed;
  for (const auto& s : *list) listed.push_back(s.name());
  EXPECT_THAT(listed, ::testing::UnorderedElementsAreArray(names));
  // The evaluations table is intact too.
  auto stored = testing::ReadStoredEvaluations(c.db(), ids[0]);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->rows, 32);
}

// The quarter car of examples/quarter-car-miga.yaml, with one series scenario added so that
// measured-data mistakes have somewhere to go.
v1::StudySpec QuarterCarWithSeries() {
  auto src = testing::SourceDir();
  EXPECT_TRUE(src.ok()) << src.status();
  v1::StudySpec spec;
  const absl::Status read =
      cli::ReadMessageFile((src.ok() ? *src : ".") + "/examples/quarter-car-miga.yaml", &spec);
  EXPECT_TRUE(read.ok()) << read;
  v1::Scenario* measured = spec.add_scenarios();
  measured->set_name("measured");
  measured->set_duration(1.0);
  measured->set_sample_rate(200);
  measured->mutable_excitation()->set_type("series");
  for (double t : {0.0, 0.5, 1.0}) {
    measured->mutable_excitation()->add_time(t);
    measured->mutable_excitation()->add_values(0.01 * t);
  }
  return spec;
}

struct BadCase {
  std::string what;
  std::function<void(v1::StudySpec&)> mutate;
  std::string field;  // the message must name it
};

TEST(ReliabilityBadInput, EveryKindOfBadSpecIsRefusedNamingItsFieldAndNothingIsStored) {
  auto cluster = StudyCluster::Start({.workers = 1, .coordinator_args = {}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto element = [](v1::StudySpec& s) {
    v1::Connection* conn = s.mutable_model()->add_connections();
    conn->set_name("suspension");
    v1::ForceElement* e = conn->add_elements();
    e->set_type("bump_stop");
    e->set_name("stop");
    return e;
  };
  auto series = [](v1::StudySpec& s) {
    return s.mutable_scenarios(1)->mutable_excitation();
  };
  const std::vector<BadCase> cases = {
      {"unknown element type", [&](auto& s) { element(s)->set_type("bump_stopp"); },
       "model.connections[0].elements[0].type"},
      {"unknown connection",
       [&](auto& s) { s.mutable_model()->add_connections()->set_name("suspensoin"); },
       "model.connections[0].name"},
      {"unknown element role",
       [&](auto& s) { (*element(s)->mutable_parameters())["stiffnes"] = 1e6; },
       "stiffnes"},
      {"unknown model parameter",
       [](auto& s) { (*s.mutable_model()->mutable_parameters())["kss"] = 1; }, "kss"},
      {"unknown excitation parameter",
       [](auto& s) { (*s.mutable_scenarios(0)->mutable_excitation()->mutable_parameters())["sede"] = 1; },
       "scenarios[0].excitation.parameters.sede"},
      // A misspelt type is named as such even when the excitation keeps its own fields.
      {"unknown excitation type", [](auto& s) {
         s.mutable_scenarios(0)->mutable_excitation()->set_type("iso8806");
       }, "scenarios[0].excitation.type"},
      {"unknown input channel",
       [](auto& s) { (*s.mutable_scenarios(0)->mutable_channels())["front_left"].set_type("step"); },
       "front_left"},
      {"NaN fixed parameter",
       [nan](auto& s) { (*s.mutable_model()->mutable_parameters())["kt"] = nan; }, "kt"},
      {"infinite fixed parameter",
       [inf](auto& s) { (*s.mutable_model()->mutable_parameters())["mu"] = inf; }, "mu"},
      {"negative mass bound", [](auto& s) {
         auto* v = s.add_variables();
         v->set_name("ms");
         v->set_lower(-100);
         v->set_upper(400);
       }, "variables[2]"},
      {"NaN excitation parameter",
       [nan](auto& s) { (*s.mutable_scenarios(0)->mutable_excitation()->mutable_parameters())["seed"] = nan; },
       "scenarios[0].excitation.parameters.seed"},
      {"negative duration", [](auto& s) { s.mutable_scenarios(0)->set_duration(-1); },
       "scenarios[0].duration"},
      {"infinite duration", [inf](auto& s) { s.mutable_scenarios(0)->set_duration(inf); },
       "scenarios[0].duration"},
      {"absurd sample rate", [](auto& s) { s.mutable_scenarios(0)->set_sample_rate(1e12); },
       "scenarios[0].sample_rate"},
      {"NaN sample rate", [nan](auto& s) { s.mutable_scenarios(0)->set_sample_rate(nan); },
       "scenarios[0].sample_rate"},
      {"absurd speed", [inf](auto& s) { s.mutable_scenarios(0)->set_speed(inf); },
       "scenarios[0].speed"},
      {"absurd batch size", [](auto& s) { s.set_batch_size(1'000'000); }, "batch_size"},
      {"negative batch size", [](auto& s) { s.set_batch_size(-5); }, "batch_size"},
      {"band above Nyquist", [](auto& s) {
         v1::Metric* m = s.add_metrics();
         m->set_scenario("road_c");
         m->set_output("body_acc");
         m->set_kind("psd_band");
         m->set_f_low(1);
         m->set_f_high(400);
       }, "metrics[1].f_high"},
      {"unknown weighting", [](auto& s) {
         s.mutable_objectives(0)->mutable_metric()->set_kind("weighted_rms");
         s.mutable_objectives(0)->mutable_metric()->set_weighting("wz");
       }, "objectives[0].metric.weighting"},
      // Measured data in a series excitation.
      {"non-monotonic time", [&](auto& s) { series(s)->set_time(1, 1.5); },
       "scenarios[1].excitation.time"},
      {"ragged series (lengths differ)", [&](auto& s) { series(s)->add_values(0.5); },
       "scenarios[1].excitation"},
      {"NaN in series data", [&](auto& s) { series(s)->set_values(2, nan); },
       "scenarios[1].excitation.values"},
      {"infinite series time", [&](auto& s) { series(s)->set_time(2, inf); },
       "scenarios[1].excitation.time"},
      {"one-sample series", [&](auto& s) {
         series(s)->clear_time();
         series(s)->clear_values();
         series(s)->add_time(0);
         series(s)->add_values(0);
       }, "scenarios[1].excitation"},
  };
  const v1::StudySpec good = QuarterCarWithSeries();
  for (const BadCase& bad : cases) {
    v1::StudySpec spec = good;
    bad.mutate(spec);
    auto study = c.client().Create(spec);
    ASSERT_FALSE(study.ok()) << bad.what << " was accepted";
    EXPECT_EQ(study.status().code(), absl::StatusCode::kInvalidArgument)
        << bad.what << ": " << study.status();
    EXPECT_THAT(std::string(study.status().message()), HasSubstr(bad.field))
        << bad.what << ": " << study.status();
  }
  auto list = c.client().List();
  ASSERT_TRUE(list.ok()) << list.status();
  EXPECT_TRUE(list->empty()) << "a refused spec was stored";
  // The unmutated spec is accepted: the refusals above are each case's own mistake.
  v1::StudySpec ok = good;
  ok.mutable_algorithm()->mutable_miga()->set_generations(1);
  auto accepted = c.client().Create(ok);
  EXPECT_TRUE(accepted.ok()) << accepted.status();
}

std::string WriteFile(const std::string& name, const std::string& text) {
  auto build = testing::BuildDir();
  const std::string path = (build.ok() ? *build : "/tmp") + "/bad-input-" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ReliabilityBadInput, MalformedYamlAndJsonSpecsAreUsageErrorsNamingTheLineAndStoreNothing) {
  auto cluster = StudyCluster::Start({.workers = 1, .coordinator_args = {}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  struct File {
    std::string name, text, where;
  };
  const std::vector<File> files = {
      {"unclosed.yaml", "name: a\nmodel: {topology: zdt1\nvariables: []\n", "unclosed.yaml:"},
      {"tabs.yaml", "name: a\nmodel:\n\t topology: zdt1\n", "tabs.yaml:"},
      // (A trailing comma is valid YAML flow syntax, so it is not among these.)
      {"missing-colon.json", "{\"name\" \"a\", \"model\": {\"topology\": \"zdt1\"}}",
       "missing-colon.json:"},
      {"unclosed.json", "{\"name\": \"a\", \"variables\": [", "unclosed.json:"},
      {"wrong-type.yaml", "name: a\nvariables: {x1: 3}\n", "variables"},
      {"binary.yaml", std::string("\x00\xff\xfe garbage \x01", 14), "binary.yaml"},
  };
  for (const File& f : files) {
    auto run = testing::RunSprung({"submit", WriteFile(f.name, f.text), "--coordinator",
                                   c.coordinator()->address()});
    ASSERT_TRUE(run.ok()) << run.status();
    EXPECT_EQ(run->exit.code, 2) << f.name << ": " << run->stderr_text;
    EXPECT_THAT(run->stderr_text, HasSubstr(f.where)) << f.name;
  }
  auto list = c.client().List();
  ASSERT_TRUE(list.ok()) << list.status();
  EXPECT_TRUE(list->empty()) << "a malformed spec was stored";
}

TEST(ReliabilityBadInput, BadCsvRecordsAreRefusedNamingTheLineAndColumn) {
  struct File {
    std::string name, text, where;
  };
  const std::vector<File> files = {
      {"ragged.csv", "t,az\n0,0.1\n0.01,0.2,9\n0.02,0.1\n", "ragged.csv:3"},
      {"backwards.csv", "t,az\n0,0.1\n0.02,0.2\n0.01,0.1\n", "backwards.csv:4"},
      {"nan.csv", "t,az\n0,0.1\n0.01,nan\n0.02,0.1\n", "nan.csv:3"},
      {"text.csv", "t,az\n0,0.1\n0.01,high\n0.02,0.1\n", "text.csv:3"},
      {"missing.csv", "t,ax\n0,0.1\n0.01,0.2\n0.02,0.1\n", "az"},
      {"empty.csv", "", "empty.csv"},
  };
  for (const File& f : files) {
    auto run = testing::RunSprung(
        {"metrics", WriteFile(f.name, f.text), "--time", "t", "--column", "az", "--json"});
    ASSERT_TRUE(run.ok()) << run.status();
    EXPECT_NE(run->exit.code, 0) << f.name;
    EXPECT_THAT(run->stderr_text, HasSubstr(f.where)) << f.name << ": " << run->stderr_text;
    EXPECT_TRUE(run->stdout_text.empty()) << f.name << " printed a result";
  }
}

}  // namespace
}  // namespace sprung
