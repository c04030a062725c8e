// Frames of a run that share a sample pattern (same size, pattern settings and drawn dimensions)
// reuse it: the second of two identical frames renders exactly as the first, and a frame with
// another pattern in between changes nothing for the frames around it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "tests/cpp/support/command.hpp"
#include "traces/format/reader.hpp"
#include "traces/format/writer.hpp"

namespace blursim::pipeline {
namespace {

TEST(FrameCarry, FramesSharingAPatternRenderAsIfAlone) {
  const test::TempDir dir;
  const std::string src = BLURSIM_SOURCE_DIR;
  const auto built =
      test::run_blursim("trace build " + src + "/traces/scenes/tests/motion_only.yaml -o '" +
                        (dir / "one.trace").string() + "'");
  ASSERT_EQ(built.exit_code, 0) << built.err;
  traces::Trace trace = traces::read_trace(dir / "one.trace");
  ASSERT_EQ(trace.frames.size(), 1u);
  const traces::Frame moving = trace.frames[0];
  traces::Frame still = moving;  // no motion: time is not drawn, so another pattern
  still.effects.motion = false;
  for (auto& d : still.draws)
    for (auto& v : d.vertices) v.clip_close = v.clip_open;
  trace.frames = {moving, moving, still, moving};
  traces::write_trace(trace, dir / "four.trace");

  const auto r = test::run_blursim(
      "run " + src + "/configs/quick.yaml -q --set scene='" + (dir / "four.trace").string() +
      "' --set output.heatmap=true --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats =
      nlohmann::json::parse(test::read_text(dir / "out" / "stats.json"))["stats"]["frame"];
  EXPECT_EQ(stats["count"], 4);
  EXPECT_EQ(stats["effects"]["motion"], 3);
  const auto file = [&](const std::string& name) { return test::read_text(dir / "out" / name); };
  for (const char* stem : {"image", "shading_heatmap"}) {
    const std::string first = file(std::string(stem) + ".exr");
    EXPECT_EQ(file(std::string(stem) + "_1.exr"), first) << stem;
    EXPECT_EQ(file(std::string(stem) + "_3.exr"), first) << stem;
  }
  EXPECT_NE(file("image_2.exr"), file("image.exr"));
}

}  // namespace
}  // namespace blursim::pipeline
