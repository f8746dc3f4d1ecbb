// One StudyCluster for a whole test binary (its members are stateless between studies),
// started on the main thread before the tests and stopped after them, as a gtest environment:
//
//   const auto* const kCluster = ::testing::AddGlobalTestEnvironment(new SharedCluster);
//   ...
//   ASSERT_NE(SharedCluster::Get(), nullptr);  // null when it could not start (the cause
//                                              // was reported as a failure in SetUp)
#ifndef SPRUNG_TESTS_SUPPORT_RELIABILITY_SHARED_CLUSTER_H_
#define SPRUNG_TESTS_SUPPORT_RELIABILITY_SHARED_CLUSTER_H_

#include <memory>

#include "gtest/gtest.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung::testing {

class SharedCluster : public ::testing::Environment {
 public:
  static StudyCluster* Get() { return Holder().get(); }
  void SetUp() override {
    auto c = StudyCluster::Start({});
    ASSERT_TRUE(c.ok()) << c.status();
    Holder() = std::move(*c);
  }
  void TearDown() override { Holder().reset(); }

 private:
  static std::unique_ptr<StudyCluster>& Holder() {
    static auto* cluster = new std::unique_ptr<StudyCluster>();
    return *cluster;
  }
};

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_RELIABILITY_SHARED_CLUSTER_H_
