// SplitMix64 (Steele, Lea, Flood 2014): the bit mixer behind the quad-key hash, the sample
// patterns' counter-based hashing and the seeded generator of the random replacement policy. Our
// own code, so the sequence for a seed is the same on every compiler and standard library (std::
// engines' distributions are not).
#pragma once

#include <cstdint>

namespace blursim {

// Stafford's "Mix13" finaliser: a bijection on 64 bits in which every input bit flips each output
// bit with probability about 1/2.
constexpr std::uint64_t splitmix64_mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  constexpr std::uint64_t next() {
    state_ += golden_gamma;
    return splitmix64_mix(state_);
  }

  // 2^64 / golden ratio: an odd increment, so the state visits every 64-bit value once.
  static constexpr std::uint64_t golden_gamma = 0x9e3779b97f4a7c15ULL;

 private:
  std::uint64_t state_;
};

}  // namespace blursim
