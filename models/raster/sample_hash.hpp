// Counter-based hashing for the sample patterns: every random number is a pure function of
// (pixel, seed, sample, dimension), so a pattern is deterministic for a seed and independent of
// the order in which pixels are asked for. Our own code: the same values on every compiler and
// standard library (std:: engines' distributions are not portable).
#pragma once

#include <cstdint>

#include "models/common/split_mix64.hpp"

namespace blursim::raster {

// Both mix with the SplitMix64 output function; its golden-ratio increment (an odd constant)
// separates consecutive counters before mixing (models/common/split_mix64.hpp).

// The key of one pixel of a frame: a hash of (px, py, seed).
constexpr std::uint64_t sample_pixel_key(std::uint32_t px, std::uint32_t py, std::uint64_t seed) {
  constexpr std::uint64_t gamma = SplitMix64::golden_gamma;
  const std::uint64_t xy = (static_cast<std::uint64_t>(py) << 32) | px;
  return splitmix64_mix(splitmix64_mix(seed + gamma) ^ (xy * gamma));
}

// A hash of a pixel key and one or two small counters (a dimension, a sample index, a purpose).
constexpr std::uint64_t sample_hash(std::uint64_t key, std::uint64_t a, std::uint64_t b = 0) {
  return splitmix64_mix(key ^ splitmix64_mix((a << 32 | b) * SplitMix64::golden_gamma + 1));
}

// The top 24 bits of a 32-bit fraction as a float in [0,1): exact (floats hold 24 bits) and never
// rounded up to 1.
constexpr float sample_unit_float(std::uint32_t bits) {
  return static_cast<float>(bits >> 8) * 0x1p-24f;
}

}  // namespace blursim::raster
