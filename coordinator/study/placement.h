// Placement: which coordinator replica runs a study that no replica holds (a new one, or one
// whose holder died). Every replica computes the same answer from the same stored view (the
// live replicas and the leases they hold), so they agree without talking to each other; when
// two views differ for a moment, the lease decides who runs it. docs/operations.md, "Several
// coordinators".
//
//   std::map<std::string, std::string> where = PlaceStudies({"s3", "s1"}, loads);
//   if (where["s1"] == me) manager.Launch(...);
#ifndef SPRUNG_COORDINATOR_STUDY_PLACEMENT_H_
#define SPRUNG_COORDINATOR_STUDY_PLACEMENT_H_

#include <map>
#include <string>
#include <vector>

#include "storage/study_store.h"

namespace sprung::coordinator {

// A live replica and how many studies it runs now.
struct ReplicaLoad {
  std::string holder;
  int studies = 0;
};

// Places `studies`, in id order, each on the replica with the fewest studies at that moment
// (counting those placed before it; ties go to the smaller holder id). Study id -> holder;
// empty when there are no replicas.
std::map<std::string, std::string> PlaceStudies(std::vector<std::string> studies,
                                                std::vector<ReplicaLoad> replicas);

// The loads of the live `replicas` plus `self` (always live: it is asking), counted from the
// leases that have not expired at `now_ms`. Leases of holders not among them are not counted.
std::vector<ReplicaLoad> LoadsFromLeases(const std::vector<storage::ReplicaRecord>& replicas,
                                         const std::vector<storage::Lease>& leases,
                                         const std::string& self, int64_t now_ms);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_PLACEMENT_H_
