// The blur bounds of `trace info` against values worked out by hand (known_frame.hpp).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace blursim::traces::test
