#include "common/hex.h"

#include <cstdint>
#include <limits>

#include "gtest/gtest.h"

namespace sprung {
namespace {

TEST(WordToHex, WritesSixteenLowercaseDigitsZeroPadded) {
  EXPECT_EQ(WordToHex(0), "0000000000000000");
  EXPECT_EQ(WordToHex(0xabcULL), "0000000000000abc");
  EXPECT_EQ(WordToHex(0x3ff0000000000000ULL), "3ff0000000000000");
  EXPECT_EQ(WordToHex(std::numeric_limits<uint64_t>::max()), "ffffffffffffffff");
}

TEST(WordFromHex, ReadsWhatWordToHexWrites) {
  for (uint64_t word : {uint64_t{0}, uint64_t{1}, uint64_t{0x0123456789abcdefULL},
                        uint64_t{0xe220a8397b1dcdafULL}, std::numeric_limits<uint64_t>::max()}) {
    EXPECT_EQ(WordFromHex(WordToHex(word)), word) << WordToHex(word);
  }
}

TEST(WordFromHex, RefusesAnythingButSixteenLowercaseHexDigits) {
  EXPECT_FALSE(WordFromHex("").has_value());
  EXPECT_FALSE(WordFromHex("000000000000000").has_value());    // 15 digits
  EXPECT_FALSE(WordFromHex("00000000000000000").has_value());  // 17 digits
  EXPECT_FALSE(WordFromHex("3FF0000000000000").has_value());   // uppercase
  EXPECT_FALSE(WordFromHex("0x00000000000000").has_value());
  EXPECT_FALSE(WordFromHex(" 000000000000000").has_value());
  EXPECT_FALSE(WordFromHex("000000000000000g").has_value());
}

}  // namespace
}  // namespace sprung
