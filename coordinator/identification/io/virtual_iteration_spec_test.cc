#include "coordinator/identification/io/virtual_iteration_spec.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

// A quarter car whose body acceleration was measured in g (scale 9.81) on a 50 Hz inline record
// of 64 samples.
v1::VirtualIterationSpec InlineSpec() {
  v1::VirtualIterationSpec spec;
  spec.set_name("inline");
  spec.mutable_model()->set_topology("quarter_car");
  spec.add_inputs("road");
  v1::ChannelMapping* out = spec.add_outputs();
  out->set_column("acc_g");
  out->set_target("body_acc");
  out->set_scale(9.81);
  out->set_offset(0.5);
  v1::MeasuredRecord* r = spec.mutable_record();
  v1::Column& column = (*r->mutable_columns())["acc_g"];
  for (int k = 0; k < 64; ++k) {
    r->add_time(1.0 + k / 50.0);
    column.add_values(0.01 * k);
  }
  spec.set_segment(16);
  return spec;
}

void ExpectFieldError(const v1::VirtualIterationSpec& spec, const std::string& field,
                      const std::string& base_dir = "") {
  const absl::Status s = VirtualIterationFromSpec(spec, base_dir).status();
  EXPECT_FALSE(s.ok()) << field;
  EXPECT_EQ(s.message().rfind(field + ":", 0), 0u) << "expected '" << field << ":' in " << s;
}

TEST(VirtualIterationSpecTest, MapsTheRecordTakesItsRateAndAppliesDefaults) {
  absl::StatusOr<VirtualIterationSetup> setup = VirtualIterationFromSpec(InlineSpec(), "");
  ASSERT_TRUE(setup.ok()) << setup.status();
  const VirtualIterationProblem& p = setup->problem;
  const VirtualIterationProblem defaults;
  EXPECT_EQ(setup->name, "inline");
  EXPECT_NEAR(p.sample_rate, 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(setup->t_start, 1.0);
  EXPECT_EQ(p.inputs, std::vector<std::string>{"road"});
  EXPECT_EQ(p.outputs, std::vector<std::string>{"body_acc"});
  ASSERT_EQ(p.targets.size(), 1u);
  ASSERT_EQ(p.targets[0].size(), 64u);
  EXPECT_DOUBLE_EQ(p.targets[0][10], 9.81 * 0.1 + 0.5);  // model value = scale * column + offset
  EXPECT_EQ(p.segment, 16);
  EXPECT_EQ(p.iterations, defaults.iterations);
  EXPECT_EQ(p.gain, defaults.gain);
  EXPECT_EQ(p.f_low, defaults.f_low);
  EXPECT_EQ(p.f_high, 0.0);
  EXPECT_EQ(p.noise_rms, defaults.noise_rms);
  EXPECT_EQ(p.regularisation, defaults.regularisation);
  EXPECT_EQ(p.seed, defaults.seed);
}

TEST(VirtualIterationSpecTest, KeepsExplicitOptions) {
  v1::VirtualIterationSpec spec = InlineSpec();
  spec.set_iterations(3);
  spec.set_gain(0.7);
  spec.set_f_low(1.5);
  spec.set_f_high(20.0);
  spec.set_noise_rms(0.002);
  spec.set_regularisation(1e-4);
  spec.set_seed(9);
  absl::StatusOr<VirtualIterationSetup> setup = VirtualIterationFromSpec(spec, "");
  ASSERT_TRUE(setup.ok()) << setup.status();
  const VirtualIterationProblem& p = setup->problem;
  EXPECT_EQ(p.iterations, 3);
  EXPECT_EQ(p.gain, 0.7);
  EXPECT_EQ(p.f_low, 1.5);
  EXPECT_EQ(p.f_high, 20.0);
  EXPECT_EQ(p.noise_rms, 0.002);
  EXPECT_EQ(p.regularisation, 1e-4);
  EXPECT_EQ(p.seed, 9u);
}

TEST(VirtualIterationSpecTest, ReadsACsvRelativeToTheSpecDirectory) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vi-spec-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "data");
  {
    std::ofstream csv(dir / "data" / "drive.csv");
    csv << "\"t\",\"road\",\"acc\",\n";
    for (int k = 0; k < 40; ++k) csv << k * 0.01 << "," << 0.0 << "," << 2.0 * k << ",\n";
  }
  v1::VirtualIterationSpec spec = InlineSpec();
  spec.mutable_record()->Clear();
  spec.mutable_record()->set_csv("data/drive.csv");
  spec.mutable_record()->set_time_column("t");
  spec.mutable_outputs(0)->set_column("acc");
  spec.mutable_outputs(0)->clear_scale();  // 0 means 1
  spec.mutable_outputs(0)->clear_offset();
  absl::StatusOr<VirtualIterationSetup> setup = VirtualIterationFromSpec(spec, dir.string());
  spec.mutable_outputs(0)->set_column("acc_g");
  ExpectFieldError(spec, "outputs[0].column", dir.string());  // not in the header
  const std::string header_error(VirtualIterationFromSpec(spec, dir.string()).status().message());
  EXPECT_NE(header_error.find("unknown column 'acc_g' of "), std::string::npos) << header_error;
  EXPECT_NE(header_error.find("drive.csv (known: t, road, acc)"), std::string::npos)
      << header_error;
  spec.mutable_outputs(0)->set_column("ACC");
  const std::string case_error(VirtualIterationFromSpec(spec, dir.string()).status().message());
  EXPECT_NE(case_error.find("(did you mean 'acc'? known: t, road, acc)"), std::string::npos)
      << case_error;
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(setup.ok()) << setup.status();
  EXPECT_NEAR(setup->problem.sample_rate, 100.0, 1e-6);
  ASSERT_EQ(setup->problem.targets[0].size(), 40u);
  EXPECT_DOUBLE_EQ(setup->problem.targets[0][7], 14.0);
}

TEST(VirtualIterationSpecTest, RefusesBadSpecsNamingTheField) {
  v1::VirtualIterationSpec spec = InlineSpec();
  spec.set_inputs(0, "kerb");
  ExpectFieldError(spec, "inputs[0]");
  spec = InlineSpec();
  spec.add_inputs("road");
  ExpectFieldError(spec, "inputs[1]");
  spec = InlineSpec();
  spec.clear_inputs();
  ExpectFieldError(spec, "inputs");
  spec = InlineSpec();
  spec.mutable_outputs(0)->set_target("seat_acc");
  ExpectFieldError(spec, "outputs[0].target");
  spec = InlineSpec();
  spec.mutable_outputs(0)->set_column("acc_mps2");
  ExpectFieldError(spec, "outputs[0].column");
  spec = InlineSpec();
  spec.mutable_outputs(0)->set_weight(2.0);
  ExpectFieldError(spec, "outputs[0].weight");
  spec = InlineSpec();
  spec.mutable_record()->set_time(30, spec.record().time(30) + 0.005);  // a quarter interval late
  ExpectFieldError(spec, "record.time[30]");
  spec = InlineSpec();
  spec.set_gain(-1.0);
  ExpectFieldError(spec, "gain");
  spec = InlineSpec();
  spec.set_f_high(40.0);  // above the 25 Hz Nyquist
  ExpectFieldError(spec, "f_high");
  spec = InlineSpec();
  spec.set_f_low(30.0);
  spec.set_f_high(20.0);
  ExpectFieldError(spec, "f_low");
  spec = InlineSpec();
  spec.set_segment(64);  // 64 samples hold one 64-sample segment, not two
  ExpectFieldError(spec, "segment");
  spec = InlineSpec();
  spec.mutable_record()->Clear();
  spec.mutable_record()->set_csv("no/such.csv");
  const absl::Status missing = VirtualIterationFromSpec(spec, "/nonexistent").status();
  EXPECT_TRUE(absl::IsNotFound(missing)) << missing;
  EXPECT_EQ(missing.message().rfind("record.csv:", 0), 0u) << missing;
}

std::string Error(const v1::VirtualIterationSpec& spec) {
  return std::string(VirtualIterationFromSpec(spec, "").status().message());
}

TEST(VirtualIterationSpecTest, UnknownChannelOutputAndColumnSuggestTheNearestAndListTheKnown) {
  v1::VirtualIterationSpec spec = InlineSpec();
  spec.set_inputs(0, "Road");
  EXPECT_EQ(Error(spec),
            "inputs[0]: unknown input channel 'Road' of model quarter_car (did you mean 'road'? "
            "known: road)");
  spec = InlineSpec();
  spec.mutable_outputs(0)->set_target("body_accel");
  EXPECT_EQ(Error(spec).rfind("outputs[0].target: unknown output 'body_accel' of model "
                              "quarter_car (did you mean 'body_acc'? known: body_disp, body_vel, "
                              "body_acc, ",
                              0),
            0u)
      << Error(spec);
  spec = InlineSpec();
  spec.mutable_outputs(0)->set_column("acc_gg");
  EXPECT_EQ(Error(spec),
            "outputs[0].column: unknown column 'acc_gg' of the record (did you mean 'acc_g'? "
            "known: acc_g)");
}

}  // namespace
}  // namespace sprung::coordinator::identification
