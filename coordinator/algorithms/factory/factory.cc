#include "coordinator/algorithms/factory/factory.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::coordinator {

std::vector<std::string> AlgorithmNames() { return {"nsga2", "miga", "bayesian"}; }

absl::StatusOr<std::unique_ptr<Algorithm>> CreateAlgorithm(const Problem& problem,
                                                           const AlgorithmOptions& options) {
  if (options.name == "nsga2") {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Nsga2> a, Nsga2::Create(problem, options.nsga2));
    return std::unique_ptr<Algorithm>(std::move(a));
  }
  if (options.name == "miga") {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Miga> a, Miga::Create(problem, options.miga));
    return std::unique_ptr<Algorithm>(std::move(a));
  }
  if (options.name == "bayesian") {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<BayesianOptimizer> a,
                            BayesianOptimizer::Create(problem, options.bayesian));
    return std::unique_ptr<Algorithm>(std::move(a));
  }
  return absl::InvalidArgumentError(absl::StrCat("unknown algorithm '", options.name, "' ",
                                                 text::KnownNamesHint(options.name,
                                                                      AlgorithmNames())));
}

}  // namespace sprung::coordinator
