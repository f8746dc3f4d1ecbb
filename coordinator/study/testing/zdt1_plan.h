// For the study-runner tests and the coordinator bench: a plan that runs NSGA-II on ZDT1
// (docs/references.md, optimiser references), whose evaluations cost next to nothing, so what
// is measured or tested is the runner itself. Header-only; linked by no product library.
#ifndef SPRUNG_COORDINATOR_STUDY_TESTING_ZDT1_PLAN_H_
#define SPRUNG_COORDINATOR_STUDY_TESTING_ZDT1_PLAN_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/nsga2.h"
#include "coordinator/study/study_plan.h"

namespace sprung::coordinator::testing {

struct Zdt1PlanOptions {
  int variables = 6;
  int population = 12;
  int generations = 5;
  int batch_size = 0;  // candidates per worker call; 0: automatic
};

inline std::unique_ptr<StudyPlan> Zdt1Plan(const std::string& id,
                                           const Zdt1PlanOptions& options = {}) {
  auto plan = std::make_unique<StudyPlan>();
  plan->study_id = id;
  auto input = std::make_shared<sim::EvaluateInput>();
  input->model.topology = "zdt1";
  input->model.parameters["n"] = options.variables;
  for (const char* f : {"f1", "f2"}) {
    sim::MetricSpec m;
    m.name = f;
    m.output = f;
    m.kind = "value";
    input->metrics.push_back(m);
  }
  plan->input = input;
  for (int i = 1; i <= options.variables; ++i) {
    plan->problem.variables.push_back(Variable{absl::StrCat("x", i), 0.0, 1.0, false, {}});
  }
  plan->problem.num_objectives = 2;
  plan->objectives = {ObjectiveDef{"f1"}, ObjectiveDef{"f2"}};
  plan->reference_point = {11, 11};
  Nsga2Options opt;
  opt.population_size = options.population;
  opt.generations = options.generations;
  opt.seed = 7;
  const Problem problem = plan->problem;
  plan->make_algorithm = [problem, opt]() -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Nsga2> a, Nsga2::Create(problem, opt));
    return std::unique_ptr<Algorithm>(std::move(a));
  };
  plan->evaluations_total = static_cast<int64_t>(options.population) * options.generations;
  plan->batch_size = options.batch_size;
  return plan;
}

}  // namespace sprung::coordinator::testing

#endif  // SPRUNG_COORDINATOR_STUDY_TESTING_ZDT1_PLAN_H_
