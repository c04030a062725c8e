// Conservative traversal bounds (MODEL.md §3): no sample the coverage test covers lies outside
// TriangleBounds::pixels(), nor in a tile (or any pixel rectangle) whose time or lens mask
// excludes its time or lens bin. Random triangles, random tiles; plus the tile walk itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "bounds_checks.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "models/raster/traversal.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

using raster::TriangleBounds;

constexpr int kT = raster::kTimeBins, kL = raster::kLensBins;
constexpr std::uint32_t kAllTime = (1u << kT) - 1, kAllLens = (1u << kL) - 1;

TEST(Bounds, NoCoveredSampleOutsideTheBoundsOrAMaskedTile) {
  GeometryRng rng(31337);
  const float W = 96, H = 64;
  long covered = 0, masked_tests = 0, skippable = 0, edge_skippable = 0, total = 0;
  for (int n = 0; n < 4000; ++n) {
    const auto tri = exaggerated(rng, rng.triangle(), 0.25);
    const float near = 0.05f;
    const raster::TriangleBounds bounds(tri, near, {W, H});
    // raster.edge_bounds: the same boxes, and the edge planes.
    const raster::TriangleBounds edged(tri, near, {W, H}, true);
    const raster::CoverageTester tester(tri, near, false);
    const auto& r = bounds.pixels();
    ASSERT_GE(r.x0, 0);
    ASSERT_GE(r.y0, 0);
    ASSERT_LE(r.x1, static_cast<int>(W));
    ASSERT_LE(r.y1, static_cast<int>(H));
    for (int s = 0; s < 150; ++s) {
      const PixelSample sample = pixel_sample(rng, tri, tester, W, H);
      if (!sample.in_view) continue;
      ++total;
      if (!sample.covered) continue;
      ++covered;
      const int px = sample.px, py = sample.py;
      const float u = sample.u, v = sample.v, t = sample.t;
      ASSERT_TRUE(px >= r.x0 && px < r.x1 && py >= r.y0 && py < r.y1)
          << "covered sample in pixel (" << px << ", " << py << ") outside bounds [" << r.x0 << ", "
          << r.x1 << ") x [" << r.y0 << ", " << r.y1 << "), triangle " << n << " path "
          << geometry::test_path_name(tri.path());
      // Aligned tiles of several sizes (clipped to the bounds, as the rasterizer does) and random
      // rectangles that contain the pixel.
      std::vector<std::array<int, 4>> rects;
      for (int ts : {1, 2, 4, 8, 16, 32}) {
        const int tx = px / ts * ts, ty = py / ts * ts;
        rects.push_back({std::max(tx, r.x0), std::max(ty, r.y0), std::min(tx + ts, r.x1),
                         std::min(ty + ts, r.y1)});
      }
      for (int k = 0; k < 3; ++k)
        rects.push_back({px - rng.integer(0, 5), py - rng.integer(0, 5), px + 1 + rng.integer(0, 5),
                         py + 1 + rng.integer(0, 5)});
      for (const auto& q : rects) {
        const float x0 = static_cast<float>(q[0]), y0 = static_cast<float>(q[1]);
        const float x1 = static_cast<float>(q[2]), y1 = static_cast<float>(q[3]);
        ++masked_tests;
        ASSERT_TRUE((bounds.time_mask(x0, y0, x1, y1) >> time_bin(t)) & 1u)
            << "time bin " << time_bin(t) << " (t " << t << ") masked in tile [" << x0 << ", " << x1
            << ") x [" << y0 << ", " << y1 << "), triangle " << n;
        ASSERT_TRUE((edged.edge_time_mask(x0, y0, x1, y1) >> time_bin(t)) & 1u)
            << "time bin " << time_bin(t) << " (t " << t << ") cut by an edge plane in tile [" << x0
            << ", " << x1 << ") x [" << y0 << ", " << y1 << "), triangle " << n << " path "
            << geometry::test_path_name(tri.path());
        ASSERT_EQ(edged.time_mask(x0, y0, x1, y1), bounds.time_mask(x0, y0, x1, y1));
        ASSERT_TRUE((bounds.lens_u_mask(x0, x1) >> lens_bin(u)) & 1u)
            << "lens u bin " << lens_bin(u) << " (u " << u << ") masked, triangle " << n;
        ASSERT_TRUE((bounds.lens_v_mask(y0, y1) >> lens_bin(v)) & 1u)
            << "lens v bin " << lens_bin(v) << " (v " << v << ") masked, triangle " << n;
        // The header's own bin functions agree with the definitions.
        ASSERT_EQ(raster::TriangleBounds::time_bin(t), time_bin(t));
        ASSERT_EQ(raster::TriangleBounds::lens_bin(u), lens_bin(u));
      }
    }
    // The masks do skip something for finite moving triangles (they are not all-ones trivially).
    if (bounds.finite() && tri.moves && !r.empty()) {
      const std::uint32_t m =
          bounds.time_mask(static_cast<float>(r.x0), static_cast<float>(r.y0),
                           static_cast<float>(r.x0 + 1), static_cast<float>(r.y0 + 1));
      if (m != kAllTime) ++skippable;
    }
    // The planes cut something the boxes keep: a pixel of the bounds, in a bin its box keeps.
    if (bounds.finite() && !r.empty()) {
      bool cuts = false;
      for (int py = r.y0; py < r.y1 && !cuts; ++py)
        for (int px = r.x0; px < r.x1 && !cuts; ++px) {
          const float x0 = static_cast<float>(px), y0 = static_cast<float>(py);
          const std::uint32_t boxes = bounds.time_mask(x0, y0, x0 + 1, y0 + 1);
          cuts = (boxes & ~edged.edge_time_mask(x0, y0, x0 + 1, y0 + 1)) != 0;
        }
      if (cuts) ++edge_skippable;
    }
  }
  std::printf(
      "bounds: %ld in-viewport samples, %ld covered, %ld tile masks checked, %ld triangles with a "
      "partial time mask at a corner, %ld where the edge planes cut a pixel's bins\n",
      total, covered, masked_tests, skippable, edge_skippable);
  EXPECT_GT(covered, 20000);
  EXPECT_GT(skippable, 10);
  EXPECT_GT(edge_skippable, 100);
}

TEST(Bounds, BehindTheNearPlaneGivesFullMasksAndStaysInTheViewport) {
  // A vertex behind the camera: no per-tile intervals (all bits set), bounds within the viewport
  // (their conservativeness is checked by the random test above, whose triangles often cross the
  // near plane).
  const glm::vec4 a(0, 0, 0, 1), b(0.5f, 0, 0, 1), c(0, 0.5f, 0, -1);
  const auto tri =
      geometry::make_triangle(a, b, c, a, b + glm::vec4(0.1f, 0, 0, 0), c,
                              geometry::make_lens_shear(1, 1, 0.2f, 2), {true, true, false}, 0.5f);
  const raster::TriangleBounds bounds(tri, 0.05f, {64, 32});
  EXPECT_FALSE(bounds.finite());
  EXPECT_GE(bounds.pixels().x0, 0);
  EXPECT_LE(bounds.pixels().x1, 64);
  EXPECT_LE(bounds.pixels().y1, 32);
  EXPECT_FALSE(bounds.pixels().empty());
  EXPECT_EQ(bounds.time_mask(0, 0, 1, 1), kAllTime);
  EXPECT_EQ(bounds.lens_u_mask(0, 1), kAllLens);
  EXPECT_EQ(bounds.lens_v_mask(0, 1), kAllLens);
  EXPECT_EQ(raster::TriangleBounds(tri, 0.05f, {64, 32}, true).edge_time_mask(0, 0, 1, 1),
            kAllTime);
  // Entirely behind the near plane: nothing can be covered; the bounds must not crash.
  const glm::vec4 d(0, 0, 0, -1), e(0.5f, 0, 0, -1), f(0, 0.5f, 0, -2);
  const auto behind = geometry::make_triangle(d, e, f, d, e, f, {}, {}, 0.5f);
  const raster::TriangleBounds bb(behind, 0.05f, {64, 32});
  EXPECT_FALSE(bb.finite());
}

TEST(Bounds, OutsideTheViewportKeepsNoBinOfItsDimensions) {
  // Moving and defocused, wholly right of a 64 x 32 viewport at both shutter ends: no pixels,
  // and the masks of its dimensions keep nothing, even over the rectangle right of the viewport
  // where its boxes lie (they are not computed).
  const glm::vec4 a(2, 0, 0, 1), b(2.5f, 0, 0, 1), c(2, 0.5f, 0, 1);
  const glm::vec4 shift(0.2f, 0.1f, 0, 0);
  const auto tri =
      geometry::make_triangle(a, b, c, a + shift, b + shift, c + shift,
                              geometry::make_lens_shear(1, 1, 0.05f, 2), {true, true, false}, 0.5f);
  ASSERT_TRUE(tri.moves && tri.defocused);
  const raster::TriangleBounds bounds(tri, 0.05f, {64, 32});
  EXPECT_TRUE(bounds.finite());
  EXPECT_TRUE(bounds.pixels().empty());
  EXPECT_EQ(bounds.time_mask(0, 0, 64, 32), 0u);
  EXPECT_EQ(bounds.lens_u_mask(0, 64), 0u);
  EXPECT_EQ(bounds.lens_v_mask(0, 32), 0u);
  EXPECT_EQ(bounds.time_mask(64, 0, 1000, 32), 0u);
  EXPECT_EQ(bounds.lens_u_mask(64, 1000), 0u);
}

TEST(Traversal, TilesCoverTheBoundsExactlyOnceInBothOrders) {
  GeometryRng rng(3);
  std::vector<raster::Tile> tiles;
  for (int n = 0; n < 100; ++n) {
    raster::PixelRect r{rng.integer(0, 60), rng.integer(0, 60), 0, 0};
    r.x1 = r.x0 + rng.integer(0, 70);
    r.y1 = r.y0 + rng.integer(0, 70);
    for (auto order : {raster::TileOrder::row_major, raster::TileOrder::morton})
      for (int ts : {1, 4, 8, 16}) {
        raster::tiles_in_order(r, ts, order, tiles);
        std::set<std::pair<int, int>> seen;
        for (const auto& t : tiles) {
          ASSERT_LE(t.x1 - t.x0, ts);
          ASSERT_LE(t.y1 - t.y0, ts);
          for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x)
              ASSERT_TRUE(seen.insert({x, y}).second) << "pixel twice";
        }
        ASSERT_EQ(static_cast<long>(seen.size()),
                  r.empty() ? 0L : static_cast<long>(r.x1 - r.x0) * (r.y1 - r.y0));
      }
  }
}

TEST(Traversal, MortonCodeInterleavesBits) {
  EXPECT_EQ(raster::morton_code(0, 0), 0u);
  EXPECT_EQ(raster::morton_code(1, 0), 1u);
  EXPECT_EQ(raster::morton_code(0, 1), 2u);
  EXPECT_EQ(raster::morton_code(3, 3), 15u);
  EXPECT_EQ(raster::morton_code(0xffffffffu, 0), 0x5555555555555555ull);
}

}  // namespace
}  // namespace blursim::test
