#include "worker/sim/models/topology.h"

#include <memory>

#include "common/status_macros.h"
#include "worker/sim/models/benchmark_model.h"
#include "worker/sim/models/cab_3dof.h"
#include "worker/sim/models/cab_6dof.h"
#include "worker/sim/models/component_rig.h"
#include "worker/sim/models/half_car.h"
#include "worker/sim/models/quarter_car.h"
#include "worker/sim/models/quarter_car_top_mount.h"

namespace sprung::sim {

double GetParameter(const ParameterValues& values, std::string_view name) {
  auto it = values.find(name);
  SPRUNG_CHECK(it != values.end());
  return it->second;
}

const std::vector<const Topology*>& Topologies() {
  static const std::vector<const Topology*>* const all = [] {
    auto* list = new std::vector<const Topology*>{&QuarterCarTopology(), &HalfCarTopology()};
    list->push_back(&Cab3DofTopology());  // truck cabs (seeds 001, 002)
    list->push_back(&Cab6DofTopology());
    list->push_back(&QuarterCarTopMountTopology());  // seed 000 damper top mount
    list->push_back(&ComponentTestTopology());  // component rigs (identification)
    // The benchmark topologies live as long as the process, like the list itself.
    for (std::unique_ptr<StaticTopology>& t : MakeBenchmarkTopologies()) {
      list->push_back(t.release());
    }
    return list;
  }();
  return *all;
}

const Topology* FindTopology(std::string_view name) {
  for (const Topology* t : Topologies()) {
    if (t->info().name == name) return t;
  }
  return nullptr;
}

}  // namespace sprung::sim
