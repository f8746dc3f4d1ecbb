// BuildWeighting: a weighting study (Kaldas et al., docs/references.md, 000): one MIGA run per
// weight vector, then each vector's optimum with its top mount's dynamic stiffness.
#include <vector>

#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"
#include "coordinator/study/weighting_algorithm.h"

namespace sprung::coordinator {
namespace {

constexpr int kMaxWeightVectors = 1000;
const std::vector<double> kDefaultStiffnessFrequencies = {1, 2, 5, 10, 20, 50, 100};

absl::Status CheckWeights(const google::protobuf::RepeatedField<double>& values, int m,
                          const std::string& field, std::vector<double>* out) {
  if (values.size() != m) {
    return FieldError(field,
                      absl::StrCat("has ", values.size(), " weights for ", m, " objectives"));
  }
  bool any = false;
  for (int i = 0; i < values.size(); ++i) {
    if (!Finite(values[i]) || values[i] < 0) {
      return FieldError(absl::StrCat(field, "[", i, "]"), "must be a finite number >= 0");
    }
    any = any || values[i] > 0;
  }
  if (!any) return FieldError(field, "every weight is zero");
  out->assign(values.begin(), values.end());
  return absl::OkStatus();
}

}  // namespace

absl::Status BuildWeighting(const v1::StudySpec& spec, const SpecLimits& limits,
                            const sim::CompiledModel& model, StudyPlan* plan) {
  const v1::WeightingOptions& w = spec.algorithm().weighting();
  const std::string f = "algorithm.weighting";
  const int m = spec.objectives_size();
  WeightingDef def;
  for (int k = 0; k < w.weights_size(); ++k) {
    std::vector<double> values;
    SPRUNG_RETURN_IF_ERROR(CheckWeights(w.weights(k).values(), m,
                                        absl::StrCat(f, ".weights[", k, "].values"), &values));
    def.weights.push_back(std::move(values));
    def.names.push_back(w.weights(k).name().empty() ? absl::StrCat("w", k) : w.weights(k).name());
  }
  if (w.grid_size() > 0) {
    if (w.grid_size() != m) {
      return FieldError(f + ".grid", absl::StrCat("has ", w.grid_size(), " entries for ", m,
                                                  " objectives (one value list per objective)"));
    }
    int64_t combos = 1;
    for (int i = 0; i < m; ++i) {
      const auto& values = w.grid(i).values();
      if (values.empty()) return FieldError(absl::StrCat(f, ".grid[", i, "].values"), "is empty");
      for (int j = 0; j < values.size(); ++j) {
        if (!Finite(values[j]) || values[j] < 0) {
          return FieldError(absl::StrCat(f, ".grid[", i, "].values[", j, "]"),
                            "must be a finite number >= 0");
        }
      }
      combos *= values.size();
      if (combos > kMaxWeightVectors) break;
    }
    // The Cartesian product, the last objective's value changing fastest.
    for (int64_t c = 0; c < combos && combos <= kMaxWeightVectors; ++c) {
      std::vector<double> vec(m);
      int64_t rest = c;
      for (int i = m - 1; i >= 0; --i) {
        const auto& values = w.grid(i).values();
        vec[i] = values[rest % values.size()];
        rest /= values.size();
      }
      if (std::all_of(vec.begin(), vec.end(), [](double v) { return v == 0; })) {
        return FieldError(f + ".grid", "includes the all-zero weight vector");
      }
      def.names.push_back(absl::StrCat("grid ", absl::StrJoin(vec, ",")));
      def.weights.push_back(std::move(vec));
    }
  }
  if (def.weights.empty()) return FieldError(f, "give weights or a grid of weight vectors");
  if (def.weights.size() > static_cast<size_t>(kMaxWeightVectors)) {
    return FieldError(f, absl::StrCat("more than ", kMaxWeightVectors, " weight vectors"));
  }
  SPRUNG_ASSIGN_OR_RETURN(MigaOptions miga, MigaFromSpec(w.miga(), f + ".miga.", spec, *plan));
  const int64_t k_count = static_cast<int64_t>(def.weights.size());
  const int64_t per_generation = k_count * miga.subpopulation_size * miga.num_islands;
  if (per_generation > limits.max_population) {
    return FieldError(
        f,
        absl::StrCat(k_count, " weight vectors x islands x subpopulation_size = ", per_generation,
                     " candidates a generation, over the limit of ", limits.max_population));
  }
  plan->evaluations_total =
      WholeGenerations(per_generation * miga.generations, per_generation, spec.max_evaluations());
  if (plan->evaluations_total <= 0) {
    return FieldError("max_evaluations", "less than one generation of every weight vector");
  }

  const bool top_mount = model.name() == "quarter_car_top_mount";
  for (int i = 0; i < w.stiffness_frequencies_hz_size(); ++i) {
    if (!top_mount) {
      return FieldError(f + ".stiffness_frequencies_hz",
                        absl::StrCat("model ", model.name(), " has no top mount"));
    }
    const double hz = w.stiffness_frequencies_hz(i);
    if (!Finite(hz) || hz <= 0 || hz > 1e4) {
      return FieldError(absl::StrCat(f, ".stiffness_frequencies_hz[", i, "]"),
                        "must be in (0, 10000] Hz");
    }
    def.stiffness_frequencies_hz.push_back(hz);
  }
  if (top_mount && def.stiffness_frequencies_hz.empty()) {
    def.stiffness_frequencies_hz = kDefaultStiffnessFrequencies;
  }
  if (w.has_stiffness_amplitude()) {
    if (!Finite(w.stiffness_amplitude()) || w.stiffness_amplitude() <= 0 ||
        w.stiffness_amplitude() > 0.1) {
      return FieldError(f + ".stiffness_amplitude", "must be in (0, 0.1] m");
    }
    def.stiffness_amplitude = w.stiffness_amplitude();
  }
  plan->make_algorithm = [problem = plan->problem, miga,
                          weights = def.weights]() -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    SPRUNG_ASSIGN_OR_RETURN(auto a, WeightingAlgorithm::Create(problem, miga, weights));
    return std::unique_ptr<Algorithm>(std::move(a));
  };
  auto probe = plan->make_algorithm();
  if (!probe.ok()) return WithPrefix(probe.status(), f + ": ");
  plan->kind = std::move(def);
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
