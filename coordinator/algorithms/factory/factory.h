// Builds an Algorithm by name, for the study runner: the study spec names the algorithm and
// carries the options of each. The returned Algorithm is owned by the caller and, like every
// Algorithm, single-threaded.
//
//   AlgorithmOptions options;
//   options.name = "miga";
//   options.miga.generations = 40;
//   SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Algorithm> a, CreateAlgorithm(problem, options));
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_FACTORY_FACTORY_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_FACTORY_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/bayesian/bayesian.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/algorithms/nsga2.h"

namespace sprung::coordinator {

struct AlgorithmOptions {
  std::string name = "nsga2";  // one of AlgorithmNames()
  Nsga2Options nsga2;          // used when name == "nsga2"
  MigaOptions miga;            // used when name == "miga"
  BayesianOptions bayesian;    // used when name == "bayesian"
};

// "nsga2", "miga", "bayesian".
std::vector<std::string> AlgorithmNames();

// INVALID_ARGUMENT for an unknown name (the message lists the known ones), invalid options
// (naming the field) or an invalid problem.
absl::StatusOr<std::unique_ptr<Algorithm>> CreateAlgorithm(const Problem& problem,
                                                           const AlgorithmOptions& options);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_FACTORY_FACTORY_H_
