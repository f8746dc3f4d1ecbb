#include "common/random.h"

#include <cmath>
#include <optional>

#include "absl/strings/str_cat.h"
#include "common/hex.h"

namespace sprung {
namespace {

uint64_t SplitMix64(uint64_t& x) {
  x += 0x9e3779b97f4a7c15ULL;
  uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Random::Random(uint64_t seed) {
  for (uint64_t& word : state_) word = SplitMix64(seed);
}

uint64_t Random::Next() {
  const uint64_t result = Rotl(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = Rotl(state_[3], 45);
  return result;
}

double Random::UniformReal() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double Random::UniformReal(double lo, double hi) { return lo + (hi - lo) * UniformReal(); }

uint64_t Random::UniformInt(uint64_t n) {
  // 2^64 mod n values at the bottom of the range would be drawn once more often than the
  // rest; rejecting them leaves exactly floor(2^64 / n) copies of each residue.
  const uint64_t threshold = (0 - n) % n;
  while (true) {
    const uint64_t r = Next();
    if (r >= threshold) return r % n;
  }
}

bool Random::Bernoulli(double p) {
  if (p <= 0.0) return false;
  if (p >= 1.0) return true;
  return UniformReal() < p;
}

double Random::Normal() {
  while (true) {
    const double u = 2.0 * UniformReal() - 1.0;
    const double v = 2.0 * UniformReal() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

std::string Random::StateToHex() const {
  std::string out;
  for (uint64_t word : state_) out += WordToHex(word);
  return out;
}

absl::StatusOr<Random::State> Random::StateFromHex(const std::string& hex) {
  State state{};
  if (hex.size() != state.size() * kHexDigitsPerWord) {
    return absl::InvalidArgumentError(
        absl::StrCat("PRNG state must be 64 hex digits, got ", hex.size()));
  }
  for (std::size_t w = 0; w < state.size(); ++w) {
    const std::optional<uint64_t> word =
        WordFromHex(absl::string_view(hex).substr(w * kHexDigitsPerWord, kHexDigitsPerWord));
    if (!word.has_value()) {
      const char c = hex[hex.find_first_not_of("0123456789abcdef")];
      return absl::InvalidArgumentError(
          absl::StrCat("PRNG state has a non-hex digit '", std::string(1, c), "'"));
    }
    state[w] = *word;
  }
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    return absl::InvalidArgumentError("PRNG state is all zero (xoshiro would emit only zeros)");
  }
  return state;
}

}  // namespace sprung
