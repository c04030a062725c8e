// The screen positions of a triangle's vertices at the bins' ends, four at a time, shared by the
// bounds (bounds.cpp) and the host's cells (time_lens_bounds.cpp). Internal to models/raster.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>

#include <glm/vec4.hpp>

#include "models/geometry/lens.hpp"
#include "models/raster/bounds.hpp"

namespace blursim::raster::detail {

// The screen position of a vertex (pixels) at N points of the shutter or of the lens, computed
// four at a time with the expressions of box() (clip_at, the shear, ndc_to_px), lane for lane
// the same floats: x and y seen from two lens positions (lo, hi), or along the lens (lo only).
template <std::size_t N>
struct Projections {
  static constexpr std::size_t padded = (N + 3) / 4 * 4;
  std::array<float, padded> x_lo, x_hi, y_lo, y_hi;
};

using F4 = float __attribute__((vector_size(16)));

inline F4 splat(float s) {
  return F4{s, s, s, s};
}

inline F4 load(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store(float* p, F4 v) {
  std::memcpy(p, &v, sizeof v);
}

inline F4 vabs(F4 a) {
  return a < F4{} ? -a : a;
}

// box_margin (bounds.hpp) of four values, with the same float operations.
inline F4 box_margin4(F4 v) {
  return splat(1e-3f) + splat(1e-5f) * vabs(v);
}

// The shutter times of the time bins' ends, j / kTimeBins, padded with more of them.
inline constexpr std::array<float, Projections<kTimeBins + 1>::padded> kShutterTimes = [] {
  std::array<float, Projections<kTimeBins + 1>::padded> t{};
  for (std::size_t j = 0; j < t.size(); ++j) t[j] = static_cast<float>(j) / kTimeBins;
  return t;
}();

// The lens positions of the lens bins' ends, -1 + 2j / kLensBins, padded likewise.
inline constexpr std::array<float, Projections<kLensBins + 1>::padded> kLensPositions = [] {
  std::array<float, Projections<kLensBins + 1>::padded> a{};
  for (std::size_t j = 0; j < a.size(); ++j)
    a[j] = -1.0f + 2.0f * static_cast<float>(j) / kLensBins;
  return a;
}();

// Vertex clip_at(open, close, t) at each time of `times`, seen from lens positions (u, v) =
// (lo, lo) and (hi, hi).
// Written into `out` (a record of some hundred bytes, not copied).
template <std::size_t N>
void projections_at(const glm::vec4& open, const glm::vec4& close,
                    const std::array<float, Projections<N>::padded>& times, float lo, float hi,
                    const geometry::LensShear& lens, geometry::Viewport viewport,
                    Projections<N>& out) {
  const F4 half = splat(0.5f), width = splat(viewport.width), height = splat(viewport.height);
  for (std::size_t j = 0; j < Projections<N>::padded; j += 4) {
    const F4 t = load(&times[j]);
    const F4 x = splat(open.x) + t * (splat(close.x) - splat(open.x));
    const F4 y = splat(open.y) + t * (splat(close.y) - splat(open.y));
    const F4 w = splat(open.w) + t * (splat(close.w) - splat(open.w));
    const F4 d = w - splat(lens.focus);
    const auto px = [&](float u) {
      return ((x + splat(u * lens.kx) * d) / w * half + half) * width;
    };
    const auto py = [&](float v) {
      return (half - (y + splat(v * lens.ky) * d) / w * half) * height;
    };
    store(&out.x_lo[j], px(lo));
    store(&out.x_hi[j], px(hi));
    store(&out.y_lo[j], py(lo));
    store(&out.y_hi[j], py(hi));
  }
}

}  // namespace blursim::raster::detail
