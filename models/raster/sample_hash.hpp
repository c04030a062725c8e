// Counter-based hashing for the sample patterns: every random number is a pure function of
// (pixel, seed, sample, dimension), so a pattern is deterministic for a seed and independent of
// the order in which pixels are asked for. Our own code: the same values on every compiler and
// standard library (std:: engines' distributions are not portable).
#pragma once

#include <cstdint>

#include "models/common/split_mix64.hpp"

namespace blursim::models {

// The SplitMix64 output function (models/common/split_mix64.hpp).
constexpr std::uint64_t sample_mix64(std::uint64_t x) {
  return splitmix64_mix(x);
}

// 2^64 / golden ratio: an odd constant that separates consecutive counters before mixing.
inline constexpr std::uint64_t sample_golden_gamma = SplitMix64::golden_gamma;

// The key of one pixel of a frame: a hash of (px, py, seed).
constexpr std::uint64_t sample_pixel_key(std::uint32_t px, std::uint32_t py, std::uint64_t seed) {
  const std::uint64_t xy = (static_cast<std::uint64_t>(py) << 32) | px;
  return sample_mix64(sample_mix64(seed + sample_golden_gamma) ^ (xy * sample_golden_gamma));
}

// A hash of a pixel key and one or two small counters (a dimension, a sample index, a purpose).
constexpr std::uint64_t sample_hash(std::uint64_t key, std::uint64_t a, std::uint64_t b = 0) {
  return sample_mix64(key ^ sample_mix64((a << 32 | b) * sample_golden_gamma + 1));
}

// The top 24 bits of a 32-bit fraction as a float in [0,1): exact (floats hold 24 bits) and never
// rounded up to 1.
constexpr float sample_unit_float(std::uint32_t bits) {
  return static_cast<float>(bits >> 8) * 0x1p-24f;
}

}  // namespace blursim::models
