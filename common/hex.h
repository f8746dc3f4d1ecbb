// A 64-bit word as exactly 16 lowercase hex digits, and back: the text form of the bit patterns
// that checkpoints store (PRNG state, IEEE 754 doubles), fixed-width so a reader can split a run
// of words without separators and every word round-trips bit for bit.
#ifndef SPRUNG_COMMON_HEX_H_
#define SPRUNG_COMMON_HEX_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/string_view.h"

namespace sprung {

inline constexpr int kHexDigitsPerWord = 16;

// `word` as 16 lowercase hex digits, most significant first, zero-padded.
std::string WordToHex(uint64_t word);

// The word written by WordToHex; nullopt unless `hex` is exactly 16 digits 0-9 or a-f (no
// uppercase, sign, prefix or whitespace, so each word has one spelling).
std::optional<uint64_t> WordFromHex(absl::string_view hex);

}  // namespace sprung

#endif  // SPRUNG_COMMON_HEX_H_
