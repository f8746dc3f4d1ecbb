// A small, fully specified pseudo-random generator so that a seed gives the same random road on
// every machine and standard library: std::mt19937 is portable but std:: distributions are not.
// Xoshiro256StarStar is Blackman and Vigna's xoshiro256** 1.0, its state filled from the seed
// by SplitMix64 as its authors recommend. Not thread-safe: one generator per thread.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_PRNG_H_
#define SPRUNG_WORKER_SIM_EXCITATION_PRNG_H_

#include <array>
#include <cstdint>

namespace sprung::sim {

// SplitMix64 (Steele, Lea and Flood 2014): one 64-bit output per call.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next();

 private:
  std::uint64_t state_;
};

class Xoshiro256StarStar {
 public:
  explicit Xoshiro256StarStar(std::uint64_t seed);
  std::uint64_t Next();
  // Uniform on [0, 1) with 53 random bits: (Next() >> 11) * 2^-53, exact in double.
  double Uniform();

 private:
  std::array<std::uint64_t, 4> s_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_PRNG_H_
