// The StudyStore contract: one parameterised GoogleTest suite that every implementation runs,
// so that the in-memory fake cannot drift from PostgreSQL. A test binary instantiates it with
// a factory that makes a fresh, empty store per test:
//
//   INSTANTIATE_TEST_SUITE_P(Memory, StudyStoreContract,
//       ::testing::Values(StoreFactory{"Memory", [] { ... }}), StoreFactoryName);
//
// Link the OBJECT library sprung_storage_contract_test to get the tests themselves.
#ifndef SPRUNG_STORAGE_TESTING_STUDY_STORE_CONTRACT_H_
#define SPRUNG_STORAGE_TESTING_STUDY_STORE_CONTRACT_H_

#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "absl/status/statusor.h"
#include "gtest/gtest.h"
#include "storage/study_store.h"

namespace sprung::storage::contract {

struct StoreFactory {
  std::string name;  // the instantiation's name in test names
  std::function<absl::StatusOr<std::unique_ptr<StudyStore>>()> make;
};

// So that test logs name the store instead of dumping the factory's bytes.
inline void PrintTo(const StoreFactory& factory, std::ostream* os) { *os << factory.name; }

inline std::string StoreFactoryName(const ::testing::TestParamInfo<StoreFactory>& info) {
  return info.param.name;
}

class StudyStoreContract : public ::testing::TestWithParam<StoreFactory> {
 protected:
  void SetUp() override {
    absl::StatusOr<std::unique_ptr<StudyStore>> store = GetParam().make();
    ASSERT_TRUE(store.ok()) << store.status();
    store_ = std::move(*store);
  }

  std::unique_ptr<StudyStore> store_;
};

// Builders for test data.
StudyRecord MakeStudy(const std::string& id, const std::string& owner = "alice");
EvaluationRecord MakeEvaluation(int64_t eval_id, int generation, const std::string& status = "ok");
// `count` evaluations with ids first_id.. , a front of the first two and a checkpoint.
GenerationCommit MakeCommit(const std::string& study_id, int generation, int64_t first_id,
                            int count);

}  // namespace sprung::storage::contract

#endif  // SPRUNG_STORAGE_TESTING_STUDY_STORE_CONTRACT_H_
