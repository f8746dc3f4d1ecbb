#include "worker/service/convert.h"

#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"
#include "worker/sim/model_definition.h"

namespace sprung::worker {
namespace {

using google::protobuf::util::MessageDifferencer;

v1::EvaluateRequest EveryRequestField() {
  v1::EvaluateRequest request;
  v1::ModelSpec* model = request.mutable_model();
  model->set_topology("quarter_car");
  (*model->mutable_parameters())["ms"] = 400.0;
  v1::Connection* connection = model->add_connections();
  connection->set_name("suspension");
  connection->set_replace_defaults(true);
  v1::ForceElement* element = connection->add_elements();
  element->set_type("linear_spring");
  element->set_name("spring");
  (*element->mutable_parameters())["k"] = 3.0e4;
  v1::Scenario* scenario = request.add_scenarios();
  scenario->set_name("road");
  scenario->set_duration(2.0);
  scenario->set_sample_rate(500.0);
  scenario->set_speed(20.0);
  scenario->mutable_excitation()->set_type("series");
  scenario->mutable_excitation()->add_time(0.0);
  scenario->mutable_excitation()->add_time(1.0);
  scenario->mutable_excitation()->add_values(0.0);
  scenario->mutable_excitation()->add_values(0.01);
  scenario->mutable_excitation()->set_road_class("C");
  (*scenario->mutable_excitation()->mutable_parameters())["seed"] = 7.0;
  v1::Excitation& rear = (*scenario->mutable_channels())["rear"];
  rear.set_type("step");
  v1::Solver* solver = scenario->mutable_solver();
  solver->set_method("rk4");
  solver->set_rtol(1e-7);
  solver->set_atol(1e-11);
  solver->set_max_step(5e-4);
  solver->set_min_step(2.5e-5);
  v1::Metric* metric = request.add_metrics();
  metric->set_name("band");
  metric->set_scenario("road");
  metric->set_output("body_acc");
  metric->set_kind("psd_band");
  metric->set_f_low(4.0);
  metric->set_f_high(8.0);
  metric->set_t_start(0.5);
  metric->set_t_end(1.5);
  v1::SeriesRequest* series = request.add_series();
  series->set_scenario("road");
  series->set_output("body_acc");
  v1::Candidate* candidate = request.add_candidates();
  candidate->set_id("c0");
  (*candidate->mutable_parameters())["ks"] = 25000.0;
  return request;
}

TEST(Convert, RequestSurvivesARoundTripThroughSimTypes) {
  const v1::EvaluateRequest request = EveryRequestField();
  const v1::EvaluateRequest back = ToProtoRequest(ToSimInput(request), ToSimCandidates(request));
  std::string difference;
  MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&difference);
  EXPECT_TRUE(differencer.Compare(request, back)) << difference;
}

// A definition's numbers: plain numbers (a leading '+' too, as YAML writes them) travel as
// numbers, expressions as text, and both come back as written or as the same value.
TEST(Convert, DefinitionNumbersTravelAsNumbersAndExpressionsAsText) {
  sim::ModelDefinition d;
  d.name = "m";
  d.bodies.push_back({"b", "+250", {"z", "pitch"}, "", "2 * a", "", {{"p", "1.5", "", ""}}});
  const v1::ModelDefinition proto = ToProto(d);
  EXPECT_EQ(proto.bodies(0).mass().number_value(), 250.0);
  EXPECT_EQ(proto.bodies(0).iyy().string_value(), "2 * a");
  EXPECT_EQ(proto.bodies(0).points(0).x().number_value(), 1.5);
  EXPECT_FALSE(proto.bodies(0).has_ixx());
  const sim::ModelDefinition back = ToSim(proto);
  EXPECT_EQ(back.bodies[0].mass, "250");
  EXPECT_EQ(back.bodies[0].iyy, "2 * a");
  EXPECT_EQ(back.bodies[0].points[0].x, "1.5");
  EXPECT_EQ(back.bodies[0].ixx, "");
}

TEST(Convert, EvaluationSurvivesARoundTripThroughSimTypes) {
  v1::Evaluation evaluation;
  evaluation.set_candidate_id("c1");
  evaluation.set_status(v1::Evaluation::INVALID);
  evaluation.set_message("ms: -5 is below the minimum 1");
  (*evaluation.mutable_metrics())["road/body_acc/rms"] = 1.25;
  evaluation.set_sim_seconds(0.5);
  v1::TimeSeries* series = evaluation.add_series();
  series->set_scenario("road");
  series->set_output("body_acc");
  series->set_sample_rate(100.0);
  series->add_values(1.0);
  series->add_values(-2.0);
  EXPECT_TRUE(MessageDifferencer::Equals(evaluation, ToProto(ToSim(evaluation))));
}

TEST(Convert, UnsetEvaluationStatusReadsAsFailedNeverOk) {
  v1::Evaluation evaluation;
  evaluation.set_candidate_id("c2");
  const sim::CandidateResult result = ToSim(evaluation);
  EXPECT_EQ(result.status, sim::EvaluationStatus::kFailed);
  EXPECT_FALSE(result.message.empty());
}

TEST(Convert, CatalogueSurvivesARoundTripThroughProto) {
  sim::Catalogue catalogue;
  catalogue.models.push_back({"quarter_car",
                              "two DOF",
                              true,
                              {{"ms", "kg", "body mass", 395.0, 1.0, 1e5}},
                              {{"body_acc", "m/s^2", "body acceleration"}},
                              {"road"},
                              {{"suspension", "body-wheel", {"spring:linear_spring"}}}});
  catalogue.element_types.push_back({"linear_spring", "F = k x", {{"k", "N/m", "", 0, 0, 1e9}}});
  catalogue.excitation_types.push_back({"step", "a step", {}});
  catalogue.metric_kinds.push_back({"rms", "root mean square", {}});
  const v1::ListModelsResponse proto = ToProto(catalogue);
  EXPECT_TRUE(MessageDifferencer::Equals(proto, ToProto(ToSim(proto))));
  ASSERT_EQ(proto.models_size(), 1);
  EXPECT_EQ(proto.models(0).parameters(0).default_value(), 395.0);
  EXPECT_EQ(proto.models(0).connections(0).default_elements(0), "spring:linear_spring");
}

}  // namespace
}  // namespace sprung::worker
