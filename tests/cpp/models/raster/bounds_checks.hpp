// What the conservative-bounds tests share (test_bounds.cpp, test_time_lens_bounds.cpp): the bins
// from their definitions in models/raster/bounds.hpp, random triangles with exaggerated blur, and
// a sample aimed at a triangle as the rasterizer forms it (pixel, then position in the pixel).
#pragma once

#include <algorithm>
#include <cmath>

#include "models/geometry/lens.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "random_geometry.hpp"

namespace blursim::test {

// kTimeBins equal time bins on [0, 1), kLensBins equal lens bins on [−1, 1] per axis.
inline int time_bin(double t) {
  return std::clamp(static_cast<int>(std::floor(t * raster::kTimeBins)), 0, raster::kTimeBins - 1);
}
inline int lens_bin(double u) {
  return std::clamp(static_cast<int>(std::floor((u + 1) * 0.5 * raster::kLensBins)), 0,
                    raster::kLensBins - 1);
}

// Huge motion and huge circles of confusion for a share of the random triangles: with
// probability `share` each, their motion (close − open) scaled up to 200 times and their lens
// shear up to 40 times.
inline geometry::Triangle5D exaggerated(GeometryRng& rng, geometry::Triangle5D tri, double share) {
  if (rng.chance(share)) {
    const auto scale = static_cast<float>(rng.uniform(2.0, 200.0));
    for (std::size_t i = 0; i < 3; ++i)
      tri.close[i] = tri.open[i] + scale * (tri.close[i] - tri.open[i]);
  }
  if (tri.defocused && rng.chance(share)) {
    const auto scale = static_cast<float>(rng.uniform(2.0, 40.0));
    tri.lens.kx *= scale;
    tri.lens.ky *= scale;
  }
  return tri;
}

// A sample aimed at `tri` (GeometryRng::sample) in a W × H viewport: whether it lands in the
// viewport, and then its pixel, its lens position and time, and whether the coverage test
// covers it at the position the rasterizer forms (pixel + offset in floats).
struct PixelSample {
  bool in_view = false, covered = false;
  int px = 0, py = 0;
  float u = 0, v = 0, t = 0;
};
inline PixelSample pixel_sample(GeometryRng& rng, const geometry::Triangle5D& tri,
                                const raster::CoverageTester& tester, float W, float H) {
  PixelSample s;
  float x, y;
  rng.sample(tri, x, y, s.u, s.v, s.t);
  const double px_pos = (x * 0.5 + 0.5) * W, py_pos = (0.5 - y * 0.5) * H;
  if (!(px_pos >= 0 && px_pos < W && py_pos >= 0 && py_pos < H)) return s;
  s.in_view = true;
  s.px = static_cast<int>(px_pos), s.py = static_cast<int>(py_pos);
  const float sx = static_cast<float>(s.px) + static_cast<float>(px_pos - s.px);
  const float sy = static_cast<float>(s.py) + static_cast<float>(py_pos - s.py);
  raster::SampleHit hit;
  s.covered = tester.test(geometry::px_to_ndc_x(sx, W), geometry::px_to_ndc_y(sy, H), s.u, s.v, s.t,
                          hit) == raster::TestResult::covered;
  return s;
}

}  // namespace blursim::test
