# The StudyStore contract test. An OBJECT library, not a static one, so that its TEST_P
# registrations are linked into every test binary that instantiates it (a static archive member
# nobody references would be dropped by the linker).
add_library(sprung_storage_contract_test OBJECT study_store_contract.cc
  study_store_contract_commit.cc study_store_contract_leases.cc)
target_link_libraries(sprung_storage_contract_test PUBLIC sprung_storage
  nlohmann_json::nlohmann_json GTest::gtest GTest::gmock)
