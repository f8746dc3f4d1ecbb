#include "tests/support/reliability/identification_specs.h"

#include <string>
#include <vector>

#include "coordinator/identification/testing/synthetic.h"

namespace sprung::testing {

namespace id = coordinator::identification;

v1::IdentificationSpec BumpStopIdentificationSpec() {
  constexpr double kRate = 100.0;
  sim::ModelSpec truth{"quarter_car", {}, {{"ks", 29300.0}, {"cs", 3000.0}}};
  truth.connections.push_back(
      {"suspension", false,
       {{"bump_stop", "stop",
         {{"gap_compression", 0.012}, {"gap_rebound", 10.0}, {"k", 4.0e7}, {"exponent", 2.0}}}}});
  const int n = static_cast<int>(5 * kRate);
  id::SyntheticOptions options;
  options.sample_rate = kRate;
  absl::StatusOr<id::Record> record = id::SimulateRecord(
      truth, {{"road", id::BandLimitedNoise(n, kRate, 0.5, 15.0, 0.015, 3)}},
      {"body_acc", "susp_travel"}, options, "drive");

  v1::IdentificationSpec spec;
  spec.set_name("bump stop through the coordinator");
  spec.mutable_model()->set_topology("quarter_car");
  v1::MeasuredRecord* r = spec.add_records();
  r->set_name("drive");
  if (record.ok()) {
    r->mutable_time()->Add(record->time.begin(), record->time.end());
    for (const auto& [name, values] : record->columns) {
      (*r->mutable_columns())[name].mutable_values()->Add(values.begin(), values.end());
    }
  }
  v1::ChannelMapping* road = spec.add_inputs();
  road->set_column("road");
  road->set_target("road");
  for (const char* output : {"body_acc", "susp_travel"}) {
    v1::ChannelMapping* o = spec.add_outputs();
    o->set_column(output);
    o->set_target(output);
  }
  auto parameter = [&](const char* name, double lower, double upper, double initial) {
    v1::IdentifiedParameter* p = spec.add_parameters();
    p->set_name(name);
    p->set_lower(lower);
    p->set_upper(upper);
    p->set_initial(initial);
  };
  parameter("ks", 10000.0, 60000.0, 20000.0);
  parameter("cs", 500.0, 8000.0, 2000.0);
  spec.mutable_fit()->set_record("drive");
  spec.mutable_fit()->set_t_end(3.0);
  spec.mutable_validation()->set_record("drive");
  spec.mutable_validation()->set_t_start(3.0);
  v1::EffectSites* sites = spec.mutable_sites();
  sites->add_connections("suspension");
  sites->set_deflection_output("susp_travel");
  sites->set_force_output("susp_force");
  sites->set_damping_parameter("cs");
  // These tests are about storing, resuming and showing a study: a library of the stop and
  // the effects that imitate it keeps the loop's decisions while the run stays short.
  for (const char* effect : {"bump_stop", "quadratic_stiffness", "cubic_stiffness"}) {
    sites->add_effects(effect);
  }
  v1::IdentificationBudget* budget = spec.mutable_budget();
  budget->set_islands(2);
  budget->set_island_size(6);
  budget->set_generations(2);
  budget->set_lm_iterations(25);
  budget->set_max_effects(1);
  budget->set_batch_size(8);
  return spec;
}

}  // namespace sprung::testing
