// Random numbers for the optimisers and the random excitations (roads, white noise): xoshiro256** (Blackman and Vigna, 2018) seeded through
// SplitMix64, with our own distributions. std:: distributions are implementation-defined, so a
// study run with libstdc++ and one run with libc++ would diverge; these are specified here and
// give the same stream everywhere. Not thread-safe: each algorithm owns one Random.
#ifndef SPRUNG_COMMON_RANDOM_H_
#define SPRUNG_COMMON_RANDOM_H_

#include <array>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace sprung {

class Random {
 public:
  using State = std::array<uint64_t, 4>;

  // The four state words are four consecutive SplitMix64 outputs from `seed`, so every seed
  // (including 0) gives a valid, well-mixed state.
  explicit Random(uint64_t seed);

  // The next 64 raw bits.
  uint64_t Next();

  // Uniform in [0, 1) with 53 random bits: (Next() >> 11) * 2^-53.
  double UniformReal();

  // Uniform in [lo, hi). REQUIRES: lo <= hi.
  double UniformReal(double lo, double hi);

  // Uniform integer in [0, n) without modulo bias (rejection of the low remainder).
  // REQUIRES: n > 0.
  uint64_t UniformInt(uint64_t n);

  // True with probability p (p <= 0 never, p >= 1 always, and no draw is spent either way, so
  // a disabled operator does not shift the stream).
  bool Bernoulli(double p);

  // Standard normal by Marsaglia's polar method (uses std::log and std::sqrt; sqrt is
  // correctly rounded by IEEE 754, log is the platform libm's).
  double Normal();

  const State& state() const { return state_; }
  void set_state(const State& state) { state_ = state; }

  // The state as 64 lowercase hex digits, and back.
  std::string StateToHex() const;
  static absl::StatusOr<State> StateFromHex(const std::string& hex);

 private:
  State state_;
};

}  // namespace sprung

#endif  // SPRUNG_COMMON_RANDOM_H_
