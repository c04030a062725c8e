// The host's per-time-bin lens masks (raster::TimeLensBounds, MODEL.md §3 host culling): no
// sample the coverage test covers has its lens bin cleared in its pixel column's or row's byte of
// its time bin, on random triangles with motion and defocus (huge motion and huge circles of
// confusion among them, and small ones blurred over many pixels); a span of pixels gives each pixel
// what it alone gives; and the masks keep fewer bins than the separable per-pixel ones they
// replace.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bounds_checks.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "models/raster/time_lens_bounds.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

constexpr int kT = raster::kTimeBins;

// A triangle of a few pixels moving up to 60 px with a circle of confusion up to 20 px across,
// in a W × H viewport: the blur regime where the cells matter.
geometry::Triangle5D small_blurred(GeometryRng& rng, float W, float H) {
  const double w = rng.uniform(0.5, 4.0), focus = rng.uniform(0.3, 6.0);
  const double cx = rng.uniform(-1.0, 1.0), cy = rng.uniform(-1.0, 1.0);
  const double mx = rng.uniform(-60.0, 60.0) * 2 / W, my = rng.uniform(-60.0, 60.0) * 2 / H;
  std::array<glm::vec4, 2 * 3> v;
  for (std::size_t i = 0; i < 3; ++i) {
    const double x = cx + rng.uniform(-4.0, 4.0) * 2 / W, y = cy + rng.uniform(-4.0, 4.0) * 2 / H;
    v[i] = glm::vec4(static_cast<float>(x * w), static_cast<float>(y * w), 0.5f,
                     static_cast<float>(w));
    v[i + 3] = v[i] + glm::vec4(static_cast<float>(mx * w), static_cast<float>(my * w), 0.0f, 0.0f);
  }
  // kx · |w − focus| / w · W / 2 = the CoC radius in pixels, up to 10.
  const double coc = rng.uniform(0.5, 10.0) * 2 / W * w / std::max(0.05, std::fabs(w - focus));
  const auto lens = geometry::make_lens_shear(1.0f, H > 0 ? W / H : 1.0f, static_cast<float>(coc),
                                              static_cast<float>(focus));
  return geometry::make_triangle(v[0], v[1], v[2], v[3], v[4], v[5], lens, {true, true, false},
                                 0.5f);
}

TEST(TimeLensBounds, NoCoveredSampleOutsideItsPixelsMasks) {
  GeometryRng rng(4242);
  const float W = 96, H = 64;
  const float near = 0.05f;
  long triangles = 0, covered = 0, cell_bits = 0, separable_bits = 0, halved = 0;
  for (int n = 0; n < 6000; ++n) {
    const auto tri = n % 2 == 0 ? exaggerated(rng, rng.triangle(), 0.3) : small_blurred(rng, W, H);
    if (!tri.moves || !tri.defocused) continue;
    const raster::TriangleBounds bounds(tri, near, {W, H});
    if (!bounds.finite() || bounds.pixels().empty()) continue;
    const raster::TimeLensBounds cells(tri, {W, H});
    if (!cells.valid()) continue;
    ++triangles;
    const raster::PixelRect& r = bounds.pixels();
    std::vector<raster::LensByTime> columns(static_cast<std::size_t>(r.x1 - r.x0));
    std::vector<raster::LensByTime> rows(static_cast<std::size_t>(r.y1 - r.y0));
    cells.columns(r.x0, r.x1, columns.data());
    cells.rows(r.y0, r.y1, rows.data());
    // A span gives each pixel what the pixel alone gives.
    long kept = 0, kept_separable = 0;
    for (int x = r.x0; x < r.x1; ++x) {
      raster::LensByTime one;
      cells.columns(x, x + 1, &one);
      ASSERT_EQ(one, columns[static_cast<std::size_t>(x - r.x0)]) << "column " << x;
      for (int k = 0; k < kT; ++k) {
        kept += std::popcount(one[static_cast<std::size_t>(k)]);
        const float x0 = static_cast<float>(x), x1 = x0 + 1;
        if ((bounds.time_mask_x(x0, x1) >> k) & 1u)
          kept_separable += std::popcount(bounds.lens_u_mask(x0, x1));
      }
    }
    cell_bits += kept;
    separable_bits += kept_separable;
    if (2 * kept < kept_separable) ++halved;
    for (int y = r.y0; y < r.y1; ++y) {
      raster::LensByTime one;
      cells.rows(y, y + 1, &one);
      ASSERT_EQ(one, rows[static_cast<std::size_t>(y - r.y0)]) << "row " << y;
    }
    const raster::CoverageTester tester(tri, near, false);
    for (int s = 0; s < 200; ++s) {
      const PixelSample sample = pixel_sample(rng, tri, tester, W, H);
      if (!sample.covered) continue;
      const int px = sample.px, py = sample.py;
      const float u = sample.u, v = sample.v, t = sample.t;
      ++covered;
      ASSERT_TRUE(px >= r.x0 && px < r.x1 && py >= r.y0 && py < r.y1);
      const auto k = static_cast<std::size_t>(time_bin(t));
      ASSERT_TRUE((columns[static_cast<std::size_t>(px - r.x0)][k] >> lens_bin(u)) & 1u)
          << "u bin " << lens_bin(u) << " (u " << u << ") cleared in column " << px
          << " at time bin " << k << " (t " << t << "), triangle " << n;
      ASSERT_TRUE((rows[static_cast<std::size_t>(py - r.y0)][k] >> lens_bin(v)) & 1u)
          << "v bin " << lens_bin(v) << " (v " << v << ") cleared in row " << py << " at time bin "
          << k << " (t " << t << "), triangle " << n;
    }
  }
  std::printf(
      "time-lens cells: %ld triangles, %ld covered samples checked; the columns keep %ld (time, "
      "u) bins against the separable masks' %ld, under half of them for %ld triangles\n",
      triangles, covered, cell_bits, separable_bits, halved);
  EXPECT_GT(triangles, 2000);
  EXPECT_GT(covered, 20000);
  // Many random triangles cover the whole viewport, where both keep everything; the cells cut
  // where the blur is large against the pixel.
  EXPECT_LT(cell_bits, separable_bits);
  EXPECT_GT(halved, 150);
}

// Spans far off the triangle mark nothing; over the screen, a triangle on it throughout the
// shutter reaches some column and some row in every time bin.
TEST(TimeLensBounds, SpansClipToTheRange) {
  const geometry::Triangle5D tri = geometry::make_triangle(
      {-0.1f, -0.1f, 0.5f, 1.0f}, {0.1f, -0.1f, 0.5f, 1.0f}, {0.0f, 0.1f, 0.5f, 1.0f},
      {0.3f, -0.1f, 0.5f, 1.0f}, {0.5f, -0.1f, 0.5f, 1.0f}, {0.4f, 0.1f, 0.5f, 1.0f},
      geometry::make_lens_shear(1.0f, 1.0f, 0.05f, 2.0f), {true, true}, 0.5f);
  ASSERT_TRUE(tri.moves && tri.defocused);
  const raster::TimeLensBounds cells(tri, {100, 100});
  ASSERT_TRUE(cells.valid());
  std::vector<raster::LensByTime> off(10);
  for (const int from : {1000, -1010}) {
    cells.columns(from, from + 10, off.data());
    for (const auto& m : off) EXPECT_EQ(m, raster::LensByTime{}) << from;
    cells.rows(from, from + 10, off.data());
    for (const auto& m : off) EXPECT_EQ(m, raster::LensByTime{}) << from;
  }
  std::vector<raster::LensByTime> columns(100), rows(100);
  cells.columns(0, 100, columns.data());
  cells.rows(0, 100, rows.data());
  for (std::size_t k = 0; k < raster::kTimeBins; ++k) {
    std::uint8_t in_columns = 0, in_rows = 0;
    for (std::size_t i = 0; i < 100; ++i) in_columns |= columns[i][k], in_rows |= rows[i][k];
    EXPECT_NE(in_columns, 0) << "time bin " << k;
    EXPECT_NE(in_rows, 0) << "time bin " << k;
  }
}

}  // namespace
}  // namespace blursim::test
