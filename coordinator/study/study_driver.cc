#include "coordinator/study/study_driver.h"

#include "coordinator/study/algorithm_driver.h"
#include "coordinator/study/identification_driver.h"

namespace sprung::coordinator {

std::unique_ptr<StudyDriver> MakeStudyDriver(const StudyPlan& plan) {
  if (plan.identification()) return std::make_unique<IdentificationDriver>();
  return std::make_unique<AlgorithmDriver>();
}

}  // namespace sprung::coordinator
