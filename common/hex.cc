#include "common/hex.h"

namespace sprung {

std::string WordToHex(uint64_t word) {
  constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(kHexDigitsPerWord, '0');
  for (int i = kHexDigitsPerWord - 1; i >= 0; --i, word >>= 4) hex[i] = kDigits[word & 0xf];
  return hex;
}

std::optional<uint64_t> WordFromHex(absl::string_view hex) {
  if (hex.size() != kHexDigitsPerWord) return std::nullopt;
  uint64_t word = 0;
  for (char c : hex) {
    int digit;
    if (c >= '0' && c <= '9') {
      digit = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      digit = c - 'a' + 10;
    } else {
      return std::nullopt;
    }
    word = (word << 4) | static_cast<uint64_t>(digit);
  }
  return word;
}

}  // namespace sprung
