// Quad-key access streams for the cache tests and the benchmark: uniform over a pool, a
// recency-skewed stream, and one that mimics raster order (8×8-pixel tiles of overlapping
// triangles, several blurred samples per pixel revisiting the same quads).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "models/cache/quad_key.hpp"
#include "models/common/split_mix64.hpp"

namespace blursim::test {

inline cache::QuadKey pool_key(std::uint64_t i) {
  // Spread a pool index over all key fields, as real keys are.
  return cache::QuadKey{static_cast<std::uint32_t>(i % 3), static_cast<std::uint32_t>(i / 64),
                        static_cast<std::int32_t>(i % 8) - 3,
                        static_cast<std::int32_t>((i / 8) % 8)};
}

inline std::vector<cache::QuadKey> uniform_stream(std::size_t length, std::uint64_t pool,
                                                  std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<cache::QuadKey> out;
  out.reserve(length);
  for (std::size_t i = 0; i < length; ++i) out.push_back(pool_key(rng.next() % pool));
  return out;
}

// With probability reuse_percent/100 repeat one of the last `window` keys, else draw a new one
// from a pool of `pool` keys.
inline std::vector<cache::QuadKey> recency_stream(std::size_t length, std::uint64_t pool,
                                                  std::uint32_t window, std::uint32_t reuse_percent,
                                                  std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<cache::QuadKey> out;
  out.reserve(length);
  for (std::size_t i = 0; i < length; ++i) {
    if (!out.empty() && rng.next() % 100 < reuse_percent) {
      const std::size_t back = 1 + rng.next() % std::min<std::size_t>(window, out.size());
      out.push_back(out[out.size() - back]);
    } else {
      out.push_back(pool_key(rng.next() % pool));
    }
  }
  return out;
}

// Triangles of random screen rectangles, each walked in 8×8 tiles, `spp` samples per pixel whose
// shading positions are jittered by up to `blur_px` (motion/defocus), quads of 2×2 pixels.
inline std::vector<cache::QuadKey> raster_stream(std::uint32_t triangles, std::uint32_t screen_px,
                                                 std::uint32_t spp, std::uint32_t blur_px,
                                                 std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<cache::QuadKey> out;
  for (std::uint32_t tri = 0; tri < triangles; ++tri) {
    const auto x0 = static_cast<std::uint32_t>(rng.next() % screen_px);
    const auto y0 = static_cast<std::uint32_t>(rng.next() % screen_px);
    const auto w = static_cast<std::uint32_t>(4 + rng.next() % 28);
    const auto h = static_cast<std::uint32_t>(4 + rng.next() % 28);
    for (std::uint32_t ty = y0 / 8; ty <= (y0 + h) / 8; ++ty) {
      for (std::uint32_t tx = x0 / 8; tx <= (x0 + w) / 8; ++tx) {
        for (std::uint32_t py = ty * 8; py < ty * 8 + 8; ++py) {
          for (std::uint32_t px = tx * 8; px < tx * 8 + 8; ++px) {
            if (px < x0 || px > x0 + w || py < y0 || py > y0 + h) continue;
            for (std::uint32_t s = 0; s < spp; ++s) {
              const auto jx = static_cast<std::int64_t>(rng.next() % (2 * blur_px + 1)) - blur_px;
              const auto jy = static_cast<std::int64_t>(rng.next() % (2 * blur_px + 1)) - blur_px;
              out.push_back(cache::QuadKey{tri / 16, tri, static_cast<std::int32_t>((px + jx) / 2),
                                           static_cast<std::int32_t>((py + jy) / 2)});
            }
          }
        }
      }
    }
  }
  return out;
}

}  // namespace blursim::test
