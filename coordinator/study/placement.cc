#include "coordinator/study/placement.h"

#include <algorithm>
#include <tuple>

namespace sprung::coordinator {

std::map<std::string, std::string> PlaceStudies(std::vector<std::string> studies,
                                                std::vector<ReplicaLoad> replicas) {
  std::map<std::string, std::string> out;
  if (replicas.empty()) return out;
  std::sort(studies.begin(), studies.end());
  for (const std::string& id : studies) {
    auto least = std::min_element(replicas.begin(), replicas.end(),
                                  [](const ReplicaLoad& a, const ReplicaLoad& b) {
                                    return std::tie(a.studies, a.holder) <
                                           std::tie(b.studies, b.holder);
                                  });
    out[id] = least->holder;
    ++least->studies;
  }
  return out;
}

std::vector<ReplicaLoad> LoadsFromLeases(const std::vector<storage::ReplicaRecord>& replicas,
                                         const std::vector<storage::Lease>& leases,
                                         const std::string& self, int64_t now_ms) {
  std::map<std::string, int> load{{self, 0}};
  for (const storage::ReplicaRecord& r : replicas) load.emplace(r.holder, 0);
  for (const storage::Lease& l : leases) {
    auto it = load.find(l.holder);
    if (it != load.end() && l.expires_at_ms > now_ms) ++it->second;
  }
  std::vector<ReplicaLoad> out;
  for (const auto& [holder, studies] : load) out.push_back({holder, studies});
  return out;
}

}  // namespace sprung::coordinator
