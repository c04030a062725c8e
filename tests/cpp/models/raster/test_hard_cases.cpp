// The hard cases of MODEL.md §3, each against the double reference: a triangle crossing w = 0
// mid-shutter, a vertex exactly at w = 0, zero-area and sliver triangles, an orientation flip
// during the shutter, motion far longer than the screen, a circle of confusion larger than the
// screen, the focal plane exactly through a vertex. No crash, no NaN on a covered result, and
// agreement with the reference outside the rounding band.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coverage_reference.hpp"
#include "models/raster/bounds.hpp"
#include "models/raster/coverage.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

using raster::CoverageTester;
using raster::SampleHit;
using raster::TestResult;

struct Outcome {
  long tests = 0, covered = 0, ref_covered = 0, disagreements = 0, outside_band = 0,
       off_edge_tests = 0, off_edge_disagreements = 0;
};

Outcome run_case(const std::string& name, const glm::vec4 (&a)[3], const glm::vec4 (&b)[3],
                 geometry::LensShear lens, geometry::EffectSwitches fx, bool cull = false,
                 int samples = 20000, float near = 0.05f) {
  const auto tri = geometry::make_triangle(a[0], a[1], a[2], b[0], b[1], b[2], lens, fx, 0.5f);
  const raster::CoverageTester tester(tri, near, cull);
  const raster::TriangleBounds bounds(tri, near, {128, 128});  // must not crash either
  (void)bounds;
  GeometryRng rng(std::hash<std::string>{}(name));
  Outcome o;
  for (int s = 0; s < samples; ++s) {
    float x, y, u, v, t;
    rng.sample(tri, x, y, u, v, t);
    bool aimed_at_edge = rng.last_on_edge();
    if (s % 4 == 0) {
      aimed_at_edge = false;  // and the whole (large) screen
      x = static_cast<float>(rng.uniform(-1, 1));
      y = static_cast<float>(rng.uniform(-1, 1));
    }
    raster::SampleHit hit;
    const raster::TestResult got = tester.test(x, y, u, v, t, hit);
    const RefResult ref = reference_cover(tri, {x, y, u, v, t}, near, cull);
    ++o.tests;
    o.off_edge_tests += aimed_at_edge ? 0 : 1;
    const bool covered = got == raster::TestResult::covered;
    o.covered += covered;
    o.ref_covered += ref.covered;
    if (covered) {
      EXPECT_TRUE(std::isfinite(hit.b[0]) && std::isfinite(hit.b[1]) && std::isfinite(hit.b[2]))
          << name << ": NaN barycentrics";
      EXPECT_TRUE(std::isfinite(hit.depth)) << name << ": NaN depth";
      EXPECT_GT(hit.w, near) << name;
    }
    if (covered != ref.covered) {
      ++o.disagreements;
      o.off_edge_disagreements += aimed_at_edge ? 0 : 1;
      if (ref.margin > 2e-5) {
        ++o.outside_band;
        if (o.outside_band < 4)
          ADD_FAILURE() << name << ": float " << covered << " reference " << ref.covered
                        << " margin " << ref.margin << " at (" << x << ", " << y << ", " << u
                        << ", " << v << ", " << t << ") tau " << ref.w;
      }
    }
  }
  EXPECT_EQ(o.outside_band, 0) << name;
  EXPECT_LE(o.off_edge_disagreements, o.off_edge_tests / 200) << name;
  return o;
}

const geometry::EffectSwitches kMotion{true, false, false};
const geometry::EffectSwitches kLens{false, true, false};
const geometry::EffectSwitches k5D{true, true, false};

TEST(HardCases, TriangleCrossingTheCameraPlaneMidShutter) {
  // The plane of the hard_cases scene: w goes from 2 to −2, so at t = 0.5 the vertices are on
  // the camera plane.
  const glm::vec4 a[3] = {{-1, -1, 1, 2}, {1, -1, 1, 2}, {0, 1, 1, 2}};
  const glm::vec4 b[3] = {{-1, -1, -3, -2}, {1, -1, -3, -2}, {0, 1, -3, -2}};
  const auto o = run_case("crosses_w0", a, b, {}, kMotion);
  EXPECT_GT(o.covered, 1000);
  // And one vertex only crossing, with the lens.
  const glm::vec4 c[3] = {{-1, -1, 1, 2}, {1, -1, 1, 2}, {0, 1, 1, 2}};
  const glm::vec4 d[3] = {{-1, -1, 1, 2}, {1, -1, 1, 2}, {0, 1, -1, -1}};
  run_case("one_vertex_crosses_w0", c, d, geometry::make_lens_shear(1, 1, 0.2f, 2), k5D);
}

TEST(HardCases, VertexExactlyAtWZero) {
  const glm::vec4 a[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0.2f, 0.3f, 0, 0}};
  const auto o = run_case("vertex_at_w0_static", a, a, {}, {});
  EXPECT_GT(o.covered, 100);
  run_case("vertex_at_w0_lens", a, a, geometry::make_lens_shear(1, 1, 0.3f, 1.5f), kLens);
  // At t = 0 only, then behind.
  const glm::vec4 b[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0.2f, 0.3f, -1, -1}};
  run_case("vertex_at_w0_open", a, b, {}, kMotion);
  // All three at w = 0: points at infinity, nothing in front of the near plane.
  const glm::vec4 c[3] = {{-0.5f, -0.5f, 0, 0}, {0.5f, -0.5f, 0, 0}, {0.2f, 0.3f, 0, 0}};
  const auto z = run_case("all_at_w0", c, c, {}, {});
  EXPECT_EQ(z.covered, 0);
}

TEST(HardCases, ZeroAreaAndSliverTriangles) {
  const glm::vec4 coincident[3] = {
      {0.1f, 0.1f, 0.5f, 1}, {0.1f, 0.1f, 0.5f, 1}, {0.1f, 0.1f, 0.5f, 1}};
  EXPECT_EQ(run_case("coincident", coincident, coincident, {}, {}).covered, 0);
  const glm::vec4 collinear[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0, 0, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}};
  EXPECT_EQ(run_case("collinear", collinear, collinear, {}, {}).covered, 0);
  const glm::vec4 two[3] = {
      {-0.5f, -0.5f, 0.5f, 1}, {-0.5f, -0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 2}};
  EXPECT_EQ(run_case("two_coincident", two, two, {}, {}).covered, 0);
  // Degenerate at one end of the shutter only.
  const glm::vec4 open_fine[3] = {
      {-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.5f, 0.5f, 1}};
  run_case("collapses_at_close", open_fine, coincident, {}, kMotion);
  // Slivers: a very thin triangle (the torus of hard_cases.yaml), static and blurred.
  const glm::vec4 sliver[3] = {
      {-0.9f, 0.0f, 0.5f, 1}, {0.9f, 0.0005f, 0.5f, 1}, {0.9f, 0.0006f, 0.5f, 1.2f}};
  const glm::vec4 sliver1[3] = {
      {-0.7f, 0.1f, 0.5f, 1}, {1.1f, 0.1005f, 0.5f, 1}, {1.1f, 0.1006f, 0.5f, 1.3f}};
  run_case("sliver_static", sliver, sliver, {}, {});
  run_case("sliver_5d", sliver, sliver1, geometry::make_lens_shear(1, 1, 0.1f, 1.1f), k5D);
}

TEST(HardCases, OrientationFlipsDuringTheShutter) {
  // Vertex 2 moves across the opposite edge: D > 0 at t = 0, D < 0 at t = 1; culling is per
  // sample (the reference culls by the sign of det[q0, q1, q2] at the sample's time).
  const glm::vec4 a[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.6f, 0.5f, 1}};
  const glm::vec4 b[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, -1.6f, 0.5f, 1}};
  const auto keep = run_case("flip_no_cull", a, b, {}, kMotion, false);
  const auto cull = run_case("flip_cull", a, b, {}, kMotion, true);
  EXPECT_GT(keep.covered, cull.covered);
  EXPECT_GT(cull.covered, 500);
  // Same, with the lens, where the flip also depends on u.
  run_case("flip_cull_5d", a, b, geometry::make_lens_shear(1, 1, 0.3f, 3), k5D, true);
}

TEST(HardCases, MotionFarLongerThanTheScreen) {
  // 2000 w-units per shutter at w = 2: the screen is crossed in about a thousandth of it.
  const glm::vec4 a[3] = {{-1000, 0, 1, 2}, {-999.6f, 0, 1, 2}, {-999.8f, 0.4f, 1, 2}};
  const glm::vec4 b[3] = {{1000, 0, 1, 2}, {1000.4f, 0, 1, 2}, {1000.2f, 0.4f, 1, 2}};
  run_case("long_motion", a, b, {}, kMotion);
  run_case("long_motion_5d", a, b, geometry::make_lens_shear(1, 1, 0.2f, 4), k5D);
  // Long motion in depth towards the camera, from far to just past the near plane.
  const glm::vec4 c[3] = {{-50, -50, 90, 100}, {50, -50, 90, 100}, {0, 50, 90, 100}};
  const glm::vec4 d[3] = {{-0.5f, -0.5f, 0, 0.01f}, {0.5f, -0.5f, 0, 0.01f}, {0, 0.5f, 0, 0.01f}};
  run_case("long_depth_motion", c, d, {}, kMotion);
}

TEST(HardCases, CircleOfConfusionLargerThanTheScreen) {
  // An object almost on the lens: |kx·(w − F)/w| ≫ 1 (NDC shift far beyond the screen).
  const glm::vec4 a[3] = {
      {-0.02f, -0.02f, 0.05f, 0.1f}, {0.02f, -0.02f, 0.05f, 0.1f}, {0, 0.02f, 0.05f, 0.1f}};
  const auto lens = geometry::make_lens_shear(1.5f, 1.5f, 0.2f, 4.0f);
  ASSERT_GT(std::fabs(lens.kx * (0.1f - 4.0f) / 0.1f), 2.0f);
  const auto o = run_case("huge_coc", a, a, lens, kLens, false, 20000, 0.05f);
  EXPECT_GT(o.covered, 100);
}

TEST(HardCases, FocalPlaneExactlyThroughAVertex) {
  // w = F at vertex 0 (which does not move with the lens) and at all three.
  const glm::vec4 a[3] = {{0.1f, 0.1f, 1, 2}, {0.9f, -0.2f, 1, 3}, {-0.5f, 0.8f, 1, 1.5f}};
  run_case("focus_at_vertex", a, a, geometry::make_lens_shear(1, 1, 0.3f, 2.0f), kLens);
  const glm::vec4 b[3] = {{0.1f, 0.1f, 1, 2}, {0.9f, -0.2f, 1, 2}, {-0.5f, 0.8f, 1, 2}};
  const auto o = run_case("all_in_focus", b, b, geometry::make_lens_shear(1, 1, 0.3f, 2.0f), kLens);
  // In focus everywhere: coverage does not depend on (u, v) at all.
  const auto lens = geometry::make_lens_shear(1, 1, 0.3f, 2.0f);
  const auto tri = geometry::make_triangle(b[0], b[1], b[2], b[0], b[1], b[2], lens, kLens, 0.5f);
  const raster::CoverageTester tester(tri, 0.05f, false);
  GeometryRng rng(1);
  for (int s = 0; s < 5000; ++s) {
    const float x = static_cast<float>(rng.uniform(-1, 1)),
                y = static_cast<float>(rng.uniform(-1, 1));
    raster::SampleHit h0, h1;
    const auto r0 = tester.test(x, y, 0, 0, 0.5f, h0);
    const auto r1 = tester.test(x, y, 0.9f, -0.3f, 0.5f, h1);
    ASSERT_EQ(r0, r1);
  }
  EXPECT_GT(o.covered, 100);
}

TEST(HardCases, HugeAndTinyCoordinatesStayFinite) {
  // Overflowing products and subnormal edge values: never a covered result with NaN.
  const glm::vec4 a[3] = {
      {-1e18f, -1e18f, 1e18f, 1e18f}, {1e18f, -1e18f, 1e18f, 1e18f}, {0, 1e18f, 1e18f, 1e18f}};
  run_case("huge", a, a, {}, {});
  const glm::vec4 b[3] = {{-1e-18f, -1e-18f, 1e-18f, 1e-18f},
                          {1e-18f, -1e-18f, 1e-18f, 1e-18f},
                          {0, 1e-18f, 1e-18f, 1e-18f}};
  const auto o = run_case("tiny", b, b, {}, {}, false, 4000);
  EXPECT_EQ(o.covered, 0);  // all behind the near plane
}

}  // namespace
}  // namespace blursim::test
