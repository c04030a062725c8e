// The memoization cache's key (MODEL.md §4): one quad of one primitive's shading grid. Kept here
// until models/shading owns it; the shading model includes this header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "models/common/split_mix64.hpp"

namespace blursim::cache {

struct QuadKey {
  std::uint32_t draw = 0;      // draw index within the frame
  std::uint32_t triangle = 0;  // triangle index within the draw; (draw, triangle) = primitive id
  std::int32_t qx = 0;         // quad coordinates in the primitive's shading grid
  std::int32_t qy = 0;

  // Cache tags hold the whole key, so equality compares every field: no false hits.
  friend constexpr bool operator==(const QuadKey&, const QuadKey&) = default;
};

// 64-bit hash of the whole key. The set index is quad_key_hash(key) mod sets (MODEL.md §6), so
// neighbouring quads and consecutive triangles must spread evenly: two rounds of the splitmix
// finaliser, the second over the primitive id xor the mixed quad coordinates.
constexpr std::uint64_t quad_key_hash(const QuadKey& key) {
  const std::uint64_t primitive = (std::uint64_t{key.draw} << 32) | key.triangle;
  const std::uint64_t quad = (std::uint64_t{static_cast<std::uint32_t>(key.qx)} << 32) |
                             static_cast<std::uint32_t>(key.qy);
  return splitmix64_mix(primitive ^ splitmix64_mix(quad + SplitMix64::golden_gamma));
}

}  // namespace blursim::cache

// So that counts of distinct keys (shading.unique_quads) can use the standard containers.
template <>
struct std::hash<blursim::cache::QuadKey> {
  std::size_t operator()(const blursim::cache::QuadKey& key) const noexcept {
    return static_cast<std::size_t>(blursim::cache::quad_key_hash(key));
  }
};
