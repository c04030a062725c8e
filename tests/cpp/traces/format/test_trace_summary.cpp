// The blur bounds of `trace info` against values worked out by hand (known_frame.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "tests/cpp/traces/format/known_frame.hpp"
#include "traces/format/trace_summary.hpp"

namespace blursim::traces::test {
namespace {

TEST(TraceSummary, ScreenMappingOfModelSection1) {
  const glm::dvec2 centre = screen_position_px({0, 0, 0, 2}, 100, 50);
  EXPECT_DOUBLE_EQ(centre.x, 50.0);
  EXPECT_DOUBLE_EQ(centre.y, 25.0);
  const glm::dvec2 corner = screen_position_px({-2, 2, 0, 2}, 100, 50);  // NDC (−1, +1): top left
  EXPECT_DOUBLE_EQ(corner.x, 0.0);
  EXPECT_DOUBLE_EQ(corner.y, 0.0);
}

TEST(TraceSummary, CircleOfConfusionIsSignedAndZeroInFocus) {
  const Camera camera{2.0f, 2.0f, 0.1f, 0.5f, 4.0f};
  EXPECT_DOUBLE_EQ(coc_radius_px(2.0, camera, 100), -12.5);
  EXPECT_DOUBLE_EQ(coc_radius_px(4.0, camera, 100), 0.0);
  EXPECT_DOUBLE_EQ(coc_radius_px(8.0, camera, 100), 6.25);
  EXPECT_DOUBLE_EQ(coc_radius_px(8.0, Camera{2.0f, 2.0f, 0.1f, 0.0f, 4.0f}, 100), 0.0);
}

TEST(TraceSummary, KnownFrame) {
  const FrameSummary s = summarize(make_known_trace().frames[0]);
  EXPECT_EQ(s.draws, 1u);
  EXPECT_EQ(s.triangles, 1u);
  EXPECT_EQ(s.vertices, 3u);
  EXPECT_EQ(s.motion.vertices, 2u);
  EXPECT_DOUBLE_EQ(s.motion.max_px, kKnownMaxMotion);
  EXPECT_DOUBLE_EQ(s.motion.mean_px, kKnownMaxMotion / 2);
  EXPECT_EQ(s.coc.positions, 5u);
  EXPECT_DOUBLE_EQ(s.coc.min_px, 0.0);
  EXPECT_DOUBLE_EQ(s.coc.max_px, 12.5);
}

TEST(TraceSummary, NothingInFrontOfTheCamera) {
  Frame frame = make_known_trace().frames[0];
  for (Vertex& v : frame.draws[0].vertices) v.clip_open.w = v.clip_close.w = 0.05f;
  const FrameSummary s = summarize(frame);
  EXPECT_EQ(s.motion.vertices, 0u);
  EXPECT_EQ(s.motion.max_px, 0.0);
  EXPECT_EQ(s.coc.positions, 0u);
}

// A triangle of the screen points a, b, c (px, at w = 1 of a 100×100 viewport) moved by
// `shift` px along x over the shutter, at depth w.
void add_triangle(Draw& draw, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double shift, float w) {
  const auto clip = [&](glm::dvec2 p, double dx) {
    const double x = ((p.x + dx) / 100.0 - 0.5) * 2.0, y = (0.5 - p.y / 100.0) * 2.0;
    return glm::vec4(static_cast<float>(x) * w, static_cast<float>(y) * w, 0.0f, w);
  };
  for (const glm::dvec2 p : {a, b, c}) {
    draw.indices.push_back(static_cast<std::uint32_t>(draw.vertices.size()));
    Vertex& v = draw.vertices.emplace_back();
    v.clip_open = clip(p, -shift / 2);
    v.clip_close = clip(p, shift / 2);
  }
}

// Against a sort and a walk over the distinct values, on values with many ties (integers, whose
// sums are exact, so the order of equal ones cannot matter).
TEST(BlurRegime, QuantilesAndAreaMedianAgainstBruteForce) {
  std::mt19937 rng(7);
  for (const std::size_t n : {1u, 2u, 3u, 10u, 11u, 100u, 1001u, 5000u}) {
    std::vector<double> values(n), areas(n);
    for (std::size_t i = 0; i < n; ++i) {
      values[i] = static_cast<double>(rng() % 17);
      areas[i] = static_cast<double>(rng() % 9);
    }
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const auto rank = [&](double q) {
      return sorted[static_cast<std::size_t>(q * static_cast<double>(n - 1))];
    };
    const Quantiles got = quantiles_of(values);
    EXPECT_EQ(got.p10, rank(0.1)) << n;
    EXPECT_EQ(got.p50, rank(0.5)) << n;
    EXPECT_EQ(got.p90, rank(0.9)) << n;
    EXPECT_EQ(got.max, sorted.back()) << n;
    double total = 0.0;
    for (const double a : areas) total += a;
    double median = sorted.back();
    for (double v = 0.0; v <= 16.0; v += 1.0) {
      double below = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (values[i] <= v) below += areas[i];
      if (below >= 0.5 * total && std::count(values.begin(), values.end(), v) > 0) {
        median = v;
        break;
      }
    }
    EXPECT_EQ(area_median(values, areas), median) << n;
  }
  EXPECT_EQ(quantiles_of({}).max, 0.0);
  EXPECT_EQ(area_median({}, {}), 0.0);
}

TEST(BlurRegime, QuantilesAndAreaMediansOfKnownTriangles) {
  Frame frame = make_known_trace().frames[0];
  frame.camera = Camera{2.0f, 2.0f, 0.1f, 0.5f, 4.0f};
  frame.draws.assign(1, Draw{});
  Draw& draw = frame.draws[0];
  // Eleven 2 px² right triangles moving 0, 1, ..., 10 px, each at w = 8 (CoC 6.25 · 100/100).
  for (int k = 0; k <= 10; ++k)
    add_triangle(draw, {10.0 + 5 * k, 10}, {12.0 + 5 * k, 10}, {10.0 + 5 * k, 12}, k, 8.0f);
  // One big triangle at rest, in focus (w = F = 4), half of it left of the screen: 800 px² in
  // all, 200 on screen (the part with x >= 0 of the right triangle (−20, 60), (20, 60),
  // (−20, 100) is the triangle (0, 60), (20, 60), (0, 80)).
  add_triangle(draw, {-20, 60}, {20, 60}, {-20, 100}, 0.0, 4.0f);
  const BlurRegime r = blur_regime(frame, 100, 100);
  ASSERT_EQ(r.triangles, 12u);
  // Motions 0, 0, 1, ..., 10 (the big one at rest): nearest rank at ⌊q·11⌋, ranks 1, 5, 9.
  EXPECT_NEAR(r.motion_px.p10, 0.0, 1e-4);
  EXPECT_NEAR(r.motion_px.p50, 4.0, 1e-4);
  EXPECT_NEAR(r.motion_px.p90, 8.0, 1e-4);
  EXPECT_NEAR(r.motion_px.max, 10.0, 1e-4);
  EXPECT_NEAR(r.coc_px.p50, 6.25, 1e-6);
  EXPECT_NEAR(r.coc_px.p10, 6.25, 1e-6);
  EXPECT_NEAR(r.coc_px.max, 6.25, 1e-6);
  EXPECT_NEAR(r.area_px2.p50, 2.0, 1e-3);
  EXPECT_NEAR(r.area_px2.max, 800.0, 1e-2);
  // On screen: 200 px² at rest and in focus against 22 px² of moving, defocused triangles.
  EXPECT_NEAR(r.motion_px_area_median, 0.0, 1e-6);
  EXPECT_NEAR(r.coc_px_area_median, 0.0, 1e-6);
  // With the big one all off screen, the medians are the small ones': the sixth of eleven by
  // motion (equal areas), 5 px.
  draw.vertices.resize(33);
  draw.indices.resize(33);
  add_triangle(draw, {-60, 60}, {-20, 60}, {-60, 100}, 0.0, 4.0f);
  const BlurRegime off = blur_regime(frame, 100, 100);
  EXPECT_NEAR(off.motion_px_area_median, 5.0, 1e-4);
  EXPECT_NEAR(off.coc_px_area_median, 6.25, 1e-6);
}

}  // namespace
}  // namespace blursim::traces::test
