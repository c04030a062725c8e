// DS with no blur shades exactly the quads per-pixel quad shading would (MODEL.md §8), counted
// independently: the samples of the frame's pattern, the double coverage reference, a depth
// buffer of our own, and the set of (triangle, pixel quad) over samples that pass the depth test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <tuple>

#include "models/raster/sample_pattern.hpp"
#include "pipeline_support.hpp"
#include "tests/cpp/models/raster/coverage_reference.hpp"

namespace blursim::test {
namespace {

// Static triangles at constant, distinct depths (z = c·w), random w per vertex, overlapping.
traces::Frame scene(std::uint64_t seed, std::uint32_t W, std::uint32_t H, std::uint32_t spp) {
  traces::Frame f = make_frame(W, H, spp);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  traces::Draw d;
  d.name = "tris";
  for (int k = 0; k < 24; ++k) {
    const double depth = 0.05 + 0.9 * (k * 37 % 24) / 24.0;  // distinct per triangle
    const double cx = U(rng) * 2 - 1, cy = U(rng) * 2 - 1, size = 0.1 + 0.6 * U(rng);
    for (int i = 0; i < 3; ++i) {
      const double w = 0.5 + 3 * U(rng);
      const double x = (cx + size * (U(rng) * 2 - 1)) * w, y = (cy + size * (U(rng) * 2 - 1)) * w;
      const glm::vec4 p(static_cast<float>(x), static_cast<float>(y), static_cast<float>(depth * w),
                        static_cast<float>(w));
      d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
      d.vertices.push_back(vertex(p, p, glm::vec4(static_cast<float>(U(rng)), 0.5f, 0.5f, 1)));
    }
  }
  // Two triangles sharing an edge, and one partly behind the camera.
  const glm::vec4 a(-0.9f, -0.9f, 0.1f, 1), b(0.9f, -0.8f, 0.1f, 1), c(0.8f, 0.9f, 0.1f, 1),
      e(-0.7f, 0.8f, 0.1f, 1);
  for (const auto& p : {a, b, c, a, c, e}) {
    d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
    d.vertices.push_back(vertex(p, p));
  }
  for (const auto& p : {glm::vec4(-0.5f, 0, 0.9f, 1), glm::vec4(0.5f, 0.1f, -0.9f, -1),
                        glm::vec4(0, 0.5f, 0.9f, 1)}) {
    d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
    d.vertices.push_back(vertex(p, p));
  }
  f.draws.push_back(d);
  return f;
}

struct Expected {
  std::uint64_t covered = 0, passed = 0, quads = 0, ambiguous = 0;
};

// Per-pixel quad shading, counted from scratch.
Expected per_pixel_quads(const config::RunConfig& c, const traces::Frame& f) {
  const std::uint32_t W = f.width, H = f.height, spp = f.spp;
  raster::PatternSettings ps;
  ps.seed = c.seed;
  ps.spp = spp;
  ps.t_ref = static_cast<float>(c.shading.t_ref);
  const raster::SamplePattern pattern(ps);
  std::vector<raster::Sample5D> samples(std::size_t{W} * H * spp);
  for (std::uint32_t y = 0; y < H; ++y)
    for (std::uint32_t x = 0; x < W; ++x)
      pattern.pixel_samples(x, y, {}, std::span(&samples[(std::size_t{y} * W + x) * spp], spp));
  std::vector<double> depth(samples.size(), INFINITY);
  Expected e;
  const auto& d = f.draws[0];
  for (std::size_t ti = 0; ti * 3 < d.indices.size(); ++ti) {
    const auto& A = d.vertices[d.indices[ti * 3]];
    const auto& B = d.vertices[d.indices[ti * 3 + 1]];
    const auto& C = d.vertices[d.indices[ti * 3 + 2]];
    geometry::Triangle5D tri;
    tri.open = {A.clip_open, B.clip_open, C.clip_open};
    tri.close = tri.open;
    tri.t_fixed = 0.5f;
    std::set<std::pair<std::uint32_t, std::uint32_t>> quads;
    for (std::uint32_t py = 0; py < H; ++py)
      for (std::uint32_t px = 0; px < W; ++px)
        for (std::uint32_t s = 0; s < spp; ++s) {
          const std::size_t i = (std::size_t{py} * W + px) * spp + s;
          const double X = px + double{samples[i].sx}, Y = py + double{samples[i].sy};
          const RefSample rs{X / W * 2 - 1, 1 - Y / H * 2, 0, 0, 0.5};
          const RefResult r = reference_cover(tri, rs, f.camera.near, false);
          if (r.margin < 1e-5) ++e.ambiguous;
          if (!r.covered) continue;
          ++e.covered;
          if (!(r.depth < depth[i])) continue;
          depth[i] = r.depth;
          ++e.passed;
          quads.insert({px / 2, py / 2});
        }
    e.quads += quads.size();
  }
  return e;
}

TEST(DsQuads, NoBlurShadesExactlyThePerPixelQuads) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const traces::Frame f = scene(seed, 64, 48, 4);
    const auto c =
        make_config("seed: " + std::to_string(seed) + "\ncache: {capacity_quads: 1048576}\n");
    FrameRun run;
    render(c, f, run);
    const Expected e = per_pixel_quads(c, f);
    std::printf(
        "seed %llu: covered %llu/%llu, passed %llu/%llu, quads %llu/%llu (ambiguous samples "
        "%llu)\n",
        static_cast<unsigned long long>(seed),
        static_cast<unsigned long long>(run.c("raster.samples_covered")),
        static_cast<unsigned long long>(e.covered),
        static_cast<unsigned long long>(run.c("depth.passed")),
        static_cast<unsigned long long>(e.passed),
        static_cast<unsigned long long>(run.c("shading.quads_shaded")),
        static_cast<unsigned long long>(e.quads), static_cast<unsigned long long>(e.ambiguous));
    auto near_equal = [&](std::uint64_t got, std::uint64_t want, const char* what) {
      const auto diff = got > want ? got - want : want - got;
      EXPECT_LE(diff, e.ambiguous)
          << what << ": pipeline " << got << ", independent count " << want;
    };
    near_equal(run.c("raster.samples_covered"), e.covered, "covered");
    near_equal(run.c("depth.passed"), e.passed, "depth.passed");
    near_equal(run.c("shading.quads_shaded"), e.quads, "quads_shaded");
    near_equal(run.c("shading.unique_quads"), e.quads, "unique_quads");
    EXPECT_EQ(run.c("shading.quads_shaded"), run.c("shading.unique_quads")) << "unbounded cache";
    EXPECT_EQ(run.c("raster.tests_by_path.2d"), run.c("raster.sample_tests"));
    EXPECT_EQ(run.c("shading.ref_fallbacks"), 1u) << "the triangle behind the camera";
  }
}

TEST(DsQuads, SmallCacheReshadesButRequestsTheSameQuads) {
  const traces::Frame f = scene(4, 64, 48, 4);
  FrameRun big, small;
  render(make_config("cache: {capacity_quads: 1048576}\n"), f, big);
  render(make_config("cache: {capacity_quads: 4}\n"), f, small);
  EXPECT_EQ(small.c("shading.unique_quads"), big.c("shading.unique_quads"));
  EXPECT_EQ(small.c("depth.passed"), big.c("depth.passed"));
  EXPECT_GE(small.c("shading.quads_shaded"), big.c("shading.quads_shaded"));
  EXPECT_GT(small.c("cache.evictions"), 0u);
  // The image does not depend on the cache: shading is a pure function of the quad.
  EXPECT_EQ(small.images.image.channel("R"), big.images.image.channel("R"));
}

}  // namespace
}  // namespace blursim::test
