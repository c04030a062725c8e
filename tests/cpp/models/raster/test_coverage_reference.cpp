// The float coverage test against the double-precision thin-lens ray reference, on random
// triangles (vertices behind the camera, triangles crossing w = 0 during the shutter, random
// lens shears) and samples aimed at them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coverage_reference.hpp"
#include "models/raster/coverage.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

using raster::CoverageTester;
using raster::SampleHit;
using raster::TestResult;

// Relative distance to a decision boundary below which float and double may disagree.
constexpr double kBand = 2e-5;

struct Tally {
  long tests = 0, covered = 0, disagreements = 0, outside_band = 0, off_edge_tests = 0,
       off_edge_disagreements = 0;
};

void compare(const geometry::Triangle5D& tri, float near, bool cull, GeometryRng& rng, int samples,
             Tally& tally) {
  const raster::CoverageTester tester(tri, near, cull);
  for (int s = 0; s < samples; ++s) {
    float x, y, u, v, t;
    rng.sample(tri, x, y, u, v, t);
    raster::SampleHit hit;
    const raster::TestResult got = tester.test(x, y, u, v, t, hit);
    const RefResult ref = reference_cover(tri, {x, y, u, v, t}, near, cull);
    ++tally.tests;
    const bool aimed_at_edge = rng.last_on_edge();
    tally.off_edge_tests += aimed_at_edge ? 0 : 1;
    const bool covered = got == raster::TestResult::covered;
    tally.covered += covered ? 1 : 0;
    if (covered) {
      ASSERT_TRUE(std::isfinite(hit.b[0]) && std::isfinite(hit.b[1]) && std::isfinite(hit.b[2]))
          << "NaN barycentrics";
      ASSERT_TRUE(std::isfinite(hit.depth) && std::isfinite(hit.w)) << "non-finite depth or w";
      ASSERT_GT(hit.w, near);
    }
    if (covered != ref.covered) {
      ++tally.disagreements;
      tally.off_edge_disagreements += aimed_at_edge ? 0 : 1;
      if (ref.margin > kBand) {
        ++tally.outside_band;
        if (tally.outside_band <= 5)
          ADD_FAILURE() << "coverage disagrees outside the band: float "
                        << (covered ? "covered" : "not covered") << " (result "
                        << static_cast<int>(got) << "), reference "
                        << (ref.covered ? "covered" : "not") << ", margin " << ref.margin
                        << ", path " << geometry::test_path_name(tri.path()) << ", sample (" << x
                        << ", " << y << ", u " << u << ", v " << v << ", t " << t << "), tau "
                        << ref.w;
      }
      continue;
    }
    // Where both cover and the sample is well inside, the barycentrics and depth agree too.
    if (covered && ref.margin > 1e-3) {
      for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(hit.b[i], ref.b[i], 2e-3 * (1.0 + std::fabs(ref.b[i]))) << "barycentric " << i;
      EXPECT_NEAR(hit.w, ref.w, 2e-3 * std::fabs(ref.w));
    }
  }
}

TEST(CoverageReference, RayAndHomogeneousReferencesAgreeAwayFromTheBand) {
  // A self-check of the reference: its ray form and the homogeneous form of MODEL.md §3.
  GeometryRng rng(11);
  long checked = 0;
  for (int n = 0; n < 2000; ++n) {
    const auto tri = rng.triangle();
    for (int s = 0; s < 50; ++s) {
      float x, y, u, v, t;
      rng.sample(tri, x, y, u, v, t);
      const RefSample smp{x, y, u, v, t};
      const RefResult ray = reference_cover(tri, smp, 0.05, false);
      if (ray.margin < 1e-9) continue;
      ++checked;
      ASSERT_EQ(ray.covered, homogeneous_cover(tri, smp, 0.05))
          << "triangle " << n << " sample " << s;
    }
  }
  EXPECT_GT(checked, 80000);
}

TEST(CoverageReference, RandomTrianglesAgreeWithTheDoubleReference) {
  GeometryRng rng(2024);
  Tally tally;
  for (int n = 0; n < 4000; ++n) {
    const auto tri = rng.triangle();
    const float near = rng.chance(0.5) ? 0.05f : static_cast<float>(rng.uniform(0.01, 1.0));
    compare(tri, near, rng.chance(0.3), rng, 100, tally);
    if (HasFatalFailure()) return;
  }
  std::printf(
      "random triangles: %ld tests, %ld covered, %ld disagreements (%ld outside the band); "
      "samples not aimed exactly at an edge: %ld tests, %ld disagreements\n",
      tally.tests, tally.covered, tally.disagreements, tally.outside_band, tally.off_edge_tests,
      tally.off_edge_disagreements);
  EXPECT_EQ(tally.outside_band, 0);
  EXPECT_GT(tally.covered, tally.tests / 10) << "the samples should hit the triangles often";
  EXPECT_LE(tally.off_edge_disagreements, tally.off_edge_tests / 1000)
      << "disagreements should be rare";
}

TEST(CoverageReference, EveryPathAgreesOnTheSameTriangle) {
  // The same moving, defocused triangle on each path: the reference is evaluated with the
  // triangle's own path (fixed time, no lens) so each cheaper test is exact for what it models.
  GeometryRng rng(7);
  Tally tally;
  for (int n = 0; n < 600; ++n) {
    std::array<glm::vec4, 3> a, b;
    for (std::size_t i = 0; i < 3; ++i) {
      a[i] = rng.clip(rng.uniform(0.5, 4));
      b[i] = rng.clip(rng.uniform(-1, 4));
    }
    const auto lens =
        geometry::make_lens_shear(1.5f, 1.5f, 0.3f, static_cast<float>(rng.uniform(0.5, 4)));
    for (int path = 0; path < 4; ++path) {
      geometry::EffectSwitches fx{(path & 1) != 0, (path & 2) != 0, false};
      const auto tri = geometry::make_triangle(a[0], a[1], a[2], b[0], b[1], b[2], lens, fx, 0.5f);
      ASSERT_EQ(static_cast<int>(tri.path()), path);
      compare(tri, 0.05f, false, rng, 60, tally);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_EQ(tally.outside_band, 0);
  EXPECT_LE(tally.off_edge_disagreements, tally.off_edge_tests / 1000);
}

TEST(CoverageReference, LensShearMatchesTheModel) {
  // kx = P00·a/F, ky = P11·a/F (MODEL.md §1), and no lens for a pinhole.
  const auto l = geometry::make_lens_shear(1.7f, 2.3f, 0.25f, 3.0f);
  EXPECT_NEAR(l.kx, 1.7 * 0.25 / 3.0, 1e-6);
  EXPECT_NEAR(l.ky, 2.3 * 0.25 / 3.0, 1e-6);
  EXPECT_FLOAT_EQ(l.focus, 3.0f);
  EXPECT_FALSE(geometry::make_lens_shear(1.7f, 2.3f, 0.0f, 3.0f).active());
  // A point on the focal plane does not move with the lens point; others move linearly in u.
  const glm::vec3 on = geometry::sheared_xyw(glm::vec4(0.3f, -0.2f, 0.5f, 3.0f), 0.7f, -0.4f, l);
  EXPECT_FLOAT_EQ(on.x, 0.3f);
  EXPECT_FLOAT_EQ(on.y, -0.2f);
  // Screen CoC of a point at w: φ = (W/2)·P00·a·(1/F − 1/w); with kx the NDC shift of u = 1 is
  // kx·(w − F)/w = P00·a·(1/F − 1/w), so φ is that times W/2 pixels.
  const double w = 1.5;
  const glm::vec3 off = geometry::sheared_xyw(glm::vec4(0.0f, 0.0f, 0.0f, 1.5f), 1.0f, 0.0f, l);
  EXPECT_NEAR(off.x / w * 0.5 * 640.0, geometry::coc_radius_px(w, 640.0, 1.7, 0.25, 3.0), 1e-4);
}

TEST(CoverageReference, MakeTrianglePicksTheCheapestExactPath) {
  const glm::vec4 a(0, 0, 0.5f, 1), b(1, 0, 0.5f, 1), c(0, 1, 0.5f, 1), d(0.1f, 0, 0.5f, 1);
  const auto lens = geometry::make_lens_shear(1, 1, 0.2f, 2);
  const auto none = geometry::make_lens_shear(1, 1, 0.0f, 2);
  auto path = [&](glm::vec4 a1, geometry::LensShear l, geometry::EffectSwitches fx) {
    return geometry::make_triangle(a, b, c, a1, b, c, l, fx, 0.5f).path();
  };
  using geometry::TestPath;
  EXPECT_EQ(path(a, lens, {true, true, false}), geometry::TestPath::lens_only);  // static vertices
  EXPECT_EQ(path(d, lens, {true, true, false}), geometry::TestPath::full5d);
  EXPECT_EQ(path(d, none, {true, true, false}), geometry::TestPath::time_only);   // no aperture
  EXPECT_EQ(path(d, lens, {false, false, false}), geometry::TestPath::static2d);  // effects off
  EXPECT_EQ(path(a, none, {true, true, true}), geometry::TestPath::full5d);  // forced general path
  // Off means: time at t_ref, lens centre.
  const auto off = geometry::make_triangle(a, b, c, d, b, c, lens, {false, false, false}, 0.25f);
  EXPECT_FLOAT_EQ(off.vertex_at(0, 0.9f).x, 0.025f);
}

}  // namespace
}  // namespace blursim::test
