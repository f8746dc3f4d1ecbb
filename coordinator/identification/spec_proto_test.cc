#include "coordinator/identification/spec_proto.h"

#include <cmath>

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

}  // namespace
}  // namespace sprung::coordinator::identification
