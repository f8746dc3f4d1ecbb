// Bad input over the wire, beyond tests/study_integration_test.cc's refused specs: oversized
// messages and fields, and names full of SQL, shell and Unicode characters, which must be
// stored and returned byte for byte. After each refusal the coordinator must still serve.
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/health_client.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using testing::StudyCluster;

// ZDT1 with three variables and four generations of eight: done in well under a second.
v1::StudySpec TinyStudy(const std::string& name) {
  v1::StudySpec spec;
  spec.set_name(name);
  spec.mutable_model()->set_topology("zdt1");
  (*spec.mutable_model()->mutable_parameters())["n"] = 3;
  for (int i = 1; i <= 3; ++i) {
    auto* v = spec.add_variables();
    v->set_name("x" + std::to_string(i));
    v->set_lower(0);
    v->set_upper(1);
  }
  for (const char* f : {"f1", "f2"}) {
    auto* o = spec.add_objectives();
    o->set_name(f);
    o->mutable_metric()->set_output(f);
    o->mutable_metric()->set_kind("value");
  }
  spec.mutable_algorithm()->mutable_nsga2()->set_population_size(8);
  spec.mutable_algorithm()->mutable_nsga2()->set_generations(4);
  return spec;
}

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

}  // namespace
}  // namespace sprung
