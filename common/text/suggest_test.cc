#include "common/text/suggest.h"

#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace sprung::text {
namespace {

const std::vector<std::string> kTopologies = {"quarter_car", "half_car", "cab_3dof", "cab_6dof"};

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("abc", ""), 3u);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("quarter_kar", "quarter_car"), 1u);
  EXPECT_EQ(EditDistance("bump_stopp", "bump_stop"), 1u);
}

TEST(EditDistance, CountsASwapOfAdjacentCharactersAsOneEdit) {
  EXPECT_EQ(EditDistance("suspensoin", "suspension"), 1u);
  EXPECT_EQ(EditDistance("ab", "ba"), 1u);
  // Optimal string alignment: a swapped pair is not edited again.
  EXPECT_EQ(EditDistance("ca", "abc"), 3u);
}

TEST(EditDistance, IgnoresAsciiCase) {
  EXPECT_EQ(EditDistance("Quarter_Car", "quarter_car"), 0u);
  EXPECT_EQ(EditDistance("ABC", "abd"), 1u);
}

TEST(EditDistance, IsSymmetric) {
  EXPECT_EQ(EditDistance("iso8806", "iso8608"), EditDistance("iso8608", "iso8806"));
  EXPECT_EQ(EditDistance("serie", "series"), EditDistance("series", "serie"));
}

TEST(NearestName, SuggestsTheNameWithinAThirdOfTheGivenLength) {
  EXPECT_EQ(NearestName("quarter_kar", kTopologies), "quarter_car");
  EXPECT_EQ(NearestName("hlf_car", kTopologies), "half_car");
  // 11 characters allow 3 edits, not 4.
  EXPECT_EQ(NearestName("quartxr_kxy", {"quarter_car"}), "");
  EXPECT_EQ(NearestName("quarter_kxy", {"quarter_car"}), "quarter_car");
}

TEST(NearestName, AllowsOneEditForShortNames) {
  EXPECT_EQ(NearestName("kk", {"k", "c"}), "k");
  EXPECT_EQ(NearestName("mss", {"ms", "mu"}), "ms");
}

TEST(NearestName, DoesNotSuggestANameSharingNothingWithTheGivenOne) {
  EXPECT_EQ(NearestName("c", {"k"}), "");
  EXPECT_EQ(NearestName("", {"k", "ms"}), "");
}

TEST(NearestName, AlwaysSuggestsACaseOnlyDifference) {
  EXPECT_EQ(NearestName("QUARTER_CAR", kTopologies), "quarter_car");
  EXPECT_EQ(NearestName("a", {"A", "B"}), "A");
}

TEST(NearestName, SuggestsNothingWhenNoNameIsNear) {
  EXPECT_EQ(NearestName("tricycle", kTopologies), "");
  EXPECT_EQ(NearestName("x", kTopologies), "");
  EXPECT_EQ(NearestName("anything", {}), "");
}

TEST(NearestName, PrefersTheNearestAndThenTheFirstListed) {
  EXPECT_EQ(NearestName("cab_4dof", kTopologies), "cab_3dof");
  EXPECT_EQ(NearestName("cab_6dofx", kTopologies), "cab_6dof");
  EXPECT_EQ(NearestName("abcdefgh", {"abcdefxy", "abcdefgx", "abcdefghi"}), "abcdefgx");
}

TEST(NearestName, SkipsNamesWhoseLengthAloneRulesThemOut) {
  // A pasted megabyte is no near miss of anything, and costs no distance table.
  EXPECT_EQ(NearestName(std::string(1 << 20, 'q'), kTopologies), "");
}

TEST(NearestName, NeverSuggestsTheGivenNameItself) {
  EXPECT_EQ(NearestName("half_car", {"half_car"}), "");
  EXPECT_EQ(NearestName("half_car", {"half_car", "half_cat"}), "half_cat");
}

TEST(KnownNamesHint, SuggestsAndListsEveryNameInTheGivenOrder) {
  EXPECT_EQ(KnownNamesHint("quarter_kar", kTopologies),
            "(did you mean 'quarter_car'? known: quarter_car, half_car, cab_3dof, cab_6dof)");
}

TEST(KnownNamesHint, ListsTheNamesWhenNoneIsNear) {
  EXPECT_EQ(KnownNamesHint("tricycle", kTopologies),
            "(known: quarter_car, half_car, cab_3dof, cab_6dof)");
}

TEST(KnownNamesHint, SaysSoWhenNoNameIsKnown) {
  EXPECT_EQ(KnownNamesHint("suspension", {}), "(known: none)");
}

TEST(KnownNamesHint, ListsUpToTwentyNamesInFull) {
  std::vector<std::string> names;
  for (int i = 0; i < 20; ++i) names.push_back("n" + std::to_string(i));
  const std::string hint = KnownNamesHint("zzz", names);
  EXPECT_EQ(hint.rfind("(known: n0, n1, ", 0), 0u) << hint;
  EXPECT_NE(hint.find(", n19)"), std::string::npos) << hint;
}

TEST(KnownNamesHint, ListsOnlyTheNearestOfManyNamesAndHowManyThereAre) {
  std::vector<std::string> names;
  for (int i = 10; i < 40; ++i) names.push_back("other_" + std::to_string(i));
  names.push_back("quarter_car");
  names.push_back("quarter_cars");
  EXPECT_EQ(KnownNamesHint("quarter_kar", names),
            "(did you mean 'quarter_car'? nearest of 32 known: quarter_car, quarter_cars, "
            "other_10, other_11, other_12, other_13, other_14, other_15)");
}

TEST(UnknownNameMessage, NamesWhatWasGivenAndAddsTheHint) {
  EXPECT_EQ(UnknownNameMessage("topology", "quarter_kar", kTopologies),
            "unknown topology 'quarter_kar' (did you mean 'quarter_car'? known: quarter_car, "
            "half_car, cab_3dof, cab_6dof)");
  EXPECT_EQ(UnknownNameMessage("element type", "x", {"linear_spring"}),
            "unknown element type 'x' (known: linear_spring)");
}

}  // namespace
}  // namespace sprung::text
