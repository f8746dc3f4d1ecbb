#include "coordinator/algorithms/factory.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/text/suggest.h"

namespace sprung::coordinator {

std::vector<std::string> AlgorithmNames() { return {"nsga2", "miga"}; }

absl::StatusOr<std::unique_ptr<Algorithm>> CreateAlgorithm(const Problem& problem,
                                                           const AlgorithmOptions& options) {
  if (options.name == "nsga2") {
    absl::StatusOr<std::unique_ptr<Nsga2>> a = Nsga2::Create(problem, options.nsga2);
    if (!a.ok()) return a.status();
    return std::unique_ptr<Algorithm>(std::move(a).value());
  }
  if (options.name == "miga") {
    absl::StatusOr<std::unique_ptr<Miga>> a = Miga::Create(problem, options.miga);
    if (!a.ok()) return a.status();
    return std::unique_ptr<Algorithm>(std::move(a).value());
  }
  return absl::InvalidArgumentError(absl::StrCat("unknown algorithm '", options.name, "' ",
                                                 text::KnownNamesHint(options.name,
                                                                      AlgorithmNames())));
}

}  // namespace sprung::coordinator
