#include "storage/study_store.h"

#include "gtest/gtest.h"

namespace sprung::storage {
namespace {

TEST(StudyState, EveryStateRoundTripsThroughItsName) {
  for (StudyState state : {StudyState::kPending, StudyState::kRunning, StudyState::kWaiting,
                           StudyState::kCompleted, StudyState::kFailed, StudyState::kCancelled}) {
    absl::StatusOr<StudyState> parsed = ParseStudyState(StudyStateName(state));
    ASSERT_TRUE(parsed.ok()) << parsed.status();
    EXPECT_EQ(*parsed, state);
  }
}

TEST(StudyState, NamesAreTheLowerCaseWordsStoredInTheDatabase) {
  EXPECT_STREQ(StudyStateName(StudyState::kPending), "pending");
  EXPECT_STREQ(StudyStateName(StudyState::kCancelled), "cancelled");
}

TEST(StudyState, UnknownNameIsAnInvalidArgument) {
  EXPECT_EQ(ParseStudyState("Running").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseStudyState("").status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sprung::storage
