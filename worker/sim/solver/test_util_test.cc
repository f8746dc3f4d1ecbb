// Holds the definitions of test_util.h; a *_test.cc so that it only links into the test binary.
#include "worker/sim/solver/test_util.h"

#include "common/status_macros.h"
#include "gtest/gtest.h"
#include "worker/sim/models/topology.h"

namespace sprung::sim::testing {

std::unique_ptr<DynamicModel> BuildModel(const ModelSpec& spec,
                                         const std::map<std::string, double>& overrides) {
  absl::StatusOr<std::unique_ptr<CompiledModel>> compiled = CompiledModel::Compile(spec);
  SPRUNG_CHECK(compiled.ok());
  absl::StatusOr<std::vector<double>> values = (*compiled)->Resolve(overrides);
  SPRUNG_CHECK(values.ok());
  return (*compiled)->Instantiate(*values);
}

int OutputIndex(const std::string& topology, const std::string& name) {
  const std::vector<OutputInfo>& outs = FindTopology(topology)->info().outputs;
  for (size_t i = 0; i < outs.size(); ++i) {
    if (outs[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no output " << name << " in " << topology;
  return 0;
}

}  // namespace sprung::sim::testing
