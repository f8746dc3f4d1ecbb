// Static models wrapping the benchmark problems of worker/sim/benchmarks: topology name =
// problem name, fixed parameter "n" (number of variables, default the problem's), variables
// x1..xn with the problem's bounds, outputs = the problem's objectives and constraints.
#ifndef SPRUNG_WORKER_SIM_MODELS_BENCHMARK_MODEL_H_
#define SPRUNG_WORKER_SIM_MODELS_BENCHMARK_MODEL_H_

#include <memory>
#include <vector>

#include "worker/sim/models/topology.h"

namespace sprung::sim {

// The name of the dimension parameter of every static model.
inline constexpr char kDimensionParameter[] = "n";

// One StaticTopology per BenchmarkProblems() entry, in that order.
std::vector<std::unique_ptr<StaticTopology>> MakeBenchmarkTopologies();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_BENCHMARK_MODEL_H_
