#include "storage/memory/memory_study_store.h"

#include "gtest/gtest.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage {
namespace {

using contract::StoreFactory;
using contract::StudyStoreContract;

INSTANTIATE_TEST_SUITE_P(Memory, StudyStoreContract,
                         ::testing::Values(StoreFactory{
                             "Memory",
                             []() -> absl::StatusOr<std::unique_ptr<StudyStore>> {
                               return std::make_unique<MemoryStudyStore>();
                             }}),
                         contract::StoreFactoryName);

}  // namespace
}  // namespace sprung::storage
