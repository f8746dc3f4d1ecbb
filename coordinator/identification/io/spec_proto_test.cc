#include "coordinator/identification/io/spec_proto.h"

#include <cmath>

#include "cli/client/proto_file.h"
#include "google/protobuf/text_format.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

v1::IdentificationSpec Spec(const std::string& text) {
  v1::IdentificationSpec spec;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &spec)) << text;
  return spec;
}

constexpr char kBase[] = R"pb(
  model { topology: "quarter_car" }
  records {
    name: "r"
    time: [ 0, 0.5, 1.0 ]
    columns { key: "road" value { values: [ 0, 1, 2 ] } }
  }
  inputs { column: "road" target: "road" scale: 0.01 }
  outputs { column: "road" target: "road_disp" }
  parameters { name: "cs" lower: 500 upper: 8000 }
  fit { record: "r" }
  validation { record: "r" }
)pb";

TEST(SpecProtoTest, AppliesDefaultsAndKeepsInlineRecords) {
  absl::StatusOr<IdentificationProblem> p = ProblemFromSpec(Spec(kBase), "");
  ASSERT_TRUE(p.ok()) << p.status();
  ASSERT_EQ(p->records.size(), 1u);
  EXPECT_EQ(p->records[0].columns.at("road")[2], 2.0);
  EXPECT_EQ(p->inputs[0].scale, 0.01);
  EXPECT_EQ(p->outputs[0].scale, 1.0);  // unset scale means 1
  EXPECT_TRUE(std::isnan(p->parameters[0].initial));
  EXPECT_EQ(p->domain, FitDomain::kTime);
  EXPECT_EQ(p->budget.max_effects, FitBudget{}.max_effects);
}

TEST(SpecProtoTest, ConstraintsCarryTheirMetricBoundSenseAndDefaultWeight) {
  absl::StatusOr<IdentificationProblem> p = ProblemFromSpec(
      Spec(std::string(kBase) + R"pb(
        constraints {
          name: "travel"
          metric { output: "susp_travel" kind: "max_abs" t_start: 0.5 }
          bound: 0.02
        }
        constraints { metric { output: "body_acc" kind: "rms" } at_least: true bound: 0.1 weight: 3 }
      )pb"),
      "");
  ASSERT_TRUE(p.ok()) << p.status();
  ASSERT_EQ(p->constraints.size(), 2u);
  EXPECT_EQ(p->constraints[0].name, "travel");
  EXPECT_EQ(p->constraints[0].metric.output, "susp_travel");
  EXPECT_EQ(p->constraints[0].metric.kind, "max_abs");
  EXPECT_EQ(p->constraints[0].metric.t_start, 0.5);
  EXPECT_FALSE(p->constraints[0].at_least);
  EXPECT_EQ(p->constraints[0].bound, 0.02);
  EXPECT_EQ(p->constraints[0].weight, 10.0);  // unset weight means 10
  EXPECT_TRUE(p->constraints[1].at_least);
  EXPECT_EQ(p->constraints[1].weight, 3.0);
  EXPECT_EQ(LimitName(p->constraints[1]), "body_acc rms");
}

TEST(SpecProtoTest, RefusesAnUnknownDomainAndAMissingCsvNamingTheField) {
  v1::IdentificationSpec spec = Spec(kBase);
  spec.set_domain("wavelet");
  absl::Status s = ProblemFromSpec(spec, "").status();
  EXPECT_TRUE(absl::IsInvalidArgument(s));
  EXPECT_NE(s.message().find("domain: unknown 'wavelet'"), std::string::npos) << s;
  spec = Spec(kBase);
  spec.mutable_records(0)->clear_time();
  spec.mutable_records(0)->clear_columns();
  spec.mutable_records(0)->set_csv("no/such/file.csv");
  s = ProblemFromSpec(spec, "/nonexistent").status();
  EXPECT_TRUE(absl::IsNotFound(s)) << s;
  EXPECT_NE(s.message().find("records[0].csv"), std::string::npos) << s;
}

// The records ProblemFromSpec makes from the inlined spec, read with no base directory, are
// bit for bit those it makes from the CSV: as given, and resampled and cut.
TEST(SpecProtoTest, InlinedRecordsAreTheRecordsTheCsvGives) {
  const std::string examples = SPRUNG_IDENTIFICATION_EXAMPLES;
  v1::IdentificationSpec spec;
  ASSERT_TRUE(
      cli::ReadMessageFile(examples + "/identify-quarter-car-bump-stop.yaml", &spec).ok());
  v1::IdentificationSpec resampled = spec;
  resampled.mutable_records(0)->set_resample_hz(40.0);
  resampled.mutable_records(0)->set_t_max(3.31);
  resampled.mutable_fit()->set_t_end(2.0);  // both windows inside the cut record
  resampled.mutable_validation()->set_t_start(2.0);
  for (const v1::IdentificationSpec& s : {spec, resampled}) {
    absl::StatusOr<IdentificationProblem> from_csv = ProblemFromSpec(s, examples);
    ASSERT_TRUE(from_csv.ok()) << from_csv.status();
    absl::StatusOr<v1::IdentificationSpec> inlined = InlineRecords(s, examples);
    ASSERT_TRUE(inlined.ok()) << inlined.status();
    const v1::MeasuredRecord& r = inlined->records(0);
    EXPECT_TRUE(r.csv().empty());
    EXPECT_TRUE(r.time_column().empty());
    EXPECT_EQ(r.resample_hz(), 0.0);
    EXPECT_EQ(r.t_max(), 0.0);
    absl::StatusOr<IdentificationProblem> from_inline = ProblemFromSpec(*inlined, "");
    ASSERT_TRUE(from_inline.ok()) << from_inline.status();
    ASSERT_EQ(from_inline->records.size(), 1u);
    const Record& a = from_csv->records[0];
    const Record& b = from_inline->records[0];
    EXPECT_EQ(b.name, "drive");
    EXPECT_EQ(b.time, a.time);  // vector ==: every sample equal
    EXPECT_EQ(b.columns, a.columns);
    EXPECT_EQ(b.columns.size(), 3u);  // road, body_acc, susp_travel (not t)
    const absl::Status valid = ValidateProblem(*from_inline);
    EXPECT_TRUE(valid.ok()) << valid;
  }
  // 800 samples at 100 Hz as given; 40 Hz up to 3.31 s after resampling.
  absl::StatusOr<v1::IdentificationSpec> inlined = InlineRecords(resampled, examples);
  ASSERT_TRUE(inlined.ok());
  EXPECT_EQ(inlined->records(0).time_size(), 133);
  EXPECT_EQ(InlineRecords(spec, examples)->records(0).time_size(), 800);
}

TEST(SpecProtoTest, InliningAMissingCsvNamesTheRecord) {
  v1::IdentificationSpec spec = Spec(kBase);
  spec.mutable_records(0)->clear_time();
  spec.mutable_records(0)->clear_columns();
  spec.mutable_records(0)->set_csv("no/such/file.csv");
  absl::Status s = InlineRecords(spec, "/nonexistent").status();
  EXPECT_TRUE(absl::IsNotFound(s)) << s;
  EXPECT_NE(s.message().find("records[0].csv"), std::string::npos) << s;
}

}  // namespace
}  // namespace sprung::coordinator::identification
