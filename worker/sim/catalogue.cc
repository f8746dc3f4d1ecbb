#include "worker/sim/catalogue.h"

#include "worker/sim/elements/element_registry.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/metrics/metric.h"
#include "worker/sim/models/topology.h"

namespace sprung::sim {

const Catalogue& GetCatalogue() {
  // Thread-safe static initialisation; never mutated afterwards.
  static const Catalogue* const catalogue = [] {
    auto* c = new Catalogue();
    for (const Topology* t : Topologies()) c->models.push_back(t->info());
    for (const ElementType& type : ElementTypes()) c->element_types.push_back(type.info);
    c->excitation_types = ExcitationTypes();
    c->metric_kinds = MetricKinds();
    return c;
  }();
  return *catalogue;
}

}  // namespace sprung::sim
