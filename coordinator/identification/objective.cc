#include "coordinator/identification/objective.h"

namespace sprung::coordinator::identification {

std::vector<int> Range(int begin, int end) {
  std::vector<int> v;
  for (int i = begin; i < end; ++i) v.push_back(i);
  return v;
}

}  // namespace sprung::coordinator::identification
