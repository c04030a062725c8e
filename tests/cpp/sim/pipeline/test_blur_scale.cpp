// The blur-amount what-if keys (effects.aperture_scale, effects.shutter_scale): scale_blur on a
// trace, and whole runs against an independent reference, the same scene built with a wider
// shutter and a larger aperture (translation only, so the scene's own motion is linear in time
// and the two must agree to rounding).
#include <gtest/gtest.h>

#include <cstring>

#include "pipeline_support.hpp"
#include "sim/io/image_compare.hpp"
#include "sim/pipeline/blur_scale.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

traces::Trace one_triangle_trace() {
  traces::Frame f = make_frame(32, 32, 4);
  f.camera.lens_radius = 0.5f;
  f.shutter.open_time = 1.0f;
  f.shutter.close_time = 3.0f;
  f.effects = {true, true};
  traces::Draw d;
  d.vertices = {vertex({-0.5f, -0.5f, 0.5f, 1.0f}, {0.5f, -0.5f, 0.5f, 1.0f}),
                vertex({0.5f, -0.5f, 0.5f, 1.0f}, {1.5f, -0.25f, 0.5f, 2.0f}),
                vertex({0.0f, 0.5f, 0.5f, 1.0f}, {0.0f, 0.5f, 0.5f, 1.0f})};  // static
  d.indices = {0, 1, 2};
  f.draws.push_back(d);
  traces::Trace t;
  t.frames.push_back(f);
  return t;
}

const traces::Vertex& vtx(const traces::Trace& t, std::size_t i) {
  return t.frames[0].draws[0].vertices[i];
}

TEST(BlurScale, ScalesOfOneLeaveTheTraceUntouched) {
  const traces::Trace before = one_triangle_trace();
  traces::Trace after = before;
  pipeline::scale_blur(after, 1.0, 1.0);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(std::memcmp(&vtx(before, i), &vtx(after, i), sizeof(traces::Vertex)), 0);
  EXPECT_EQ(after.frames[0].camera.lens_radius, 0.5f);
  EXPECT_TRUE(after.frames[0].effects.motion);
}

TEST(BlurScale, TheShutterScalesAboutItsMiddle) {
  const traces::Trace before = one_triangle_trace();
  traces::Trace after = before;
  pipeline::scale_blur(after, 1.0, 0.5);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& b = vtx(before, i);
    const auto& a = vtx(after, i);
    const glm::vec4 mid_before = 0.5f * (b.clip_open + b.clip_close);
    const glm::vec4 mid_after = 0.5f * (a.clip_open + a.clip_close);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(mid_after[k], mid_before[k], 1e-6f);
      EXPECT_NEAR(a.clip_close[k] - a.clip_open[k], 0.5f * (b.clip_close[k] - b.clip_open[k]),
                  1e-6f);
    }
  }
  EXPECT_EQ(std::memcmp(&vtx(before, 2), &vtx(after, 2), sizeof(traces::Vertex)), 0);
  EXPECT_FLOAT_EQ(after.frames[0].shutter.open_time, 1.5f);
  EXPECT_FLOAT_EQ(after.frames[0].shutter.close_time, 2.5f);
  EXPECT_TRUE(after.frames[0].effects.motion);
}

TEST(BlurScale, ZeroScalesRemoveTheEffects) {
  traces::Trace t = one_triangle_trace();
  pipeline::scale_blur(t, 0.0, 0.0);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(vtx(t, i).clip_open, vtx(t, i).clip_close);
  EXPECT_FALSE(t.frames[0].effects.motion);
  EXPECT_FALSE(t.frames[0].effects.defocus);
  EXPECT_EQ(t.frames[0].camera.lens_radius, 0.0f);
}

// Zero scales on a blurred scene: no sample takes a time or lens path (MODEL.md §10: no motion,
// no time dimension; no lens, no defocus) and the frame counts neither effect.
TEST(BlurScale, ZeroScalesSimulateNoTimeAndNoLens) {
  TempDir dir;
  const std::string scene = scene_set("traces/scenes/tests/hard_cases.yaml");
  ASSERT_TRUE(run_command("configs/quick.yaml",
                          {scene, "frame.width=96", "frame.height=54", "effects.aperture_scale=0",
                           "effects.shutter_scale=0"},
                          dir / "zero"));
  const auto j = read_json(dir / "zero" / "stats.json");
  EXPECT_GT(count(j, "raster.sample_tests"), 0u);
  EXPECT_EQ(count(j, "raster.tests_by_path.2d"), count(j, "raster.sample_tests"));
  EXPECT_EQ(count(j, "frame.effects.motion"), 0u);
  EXPECT_EQ(count(j, "frame.effects.defocus"), 0u);
}

std::string moving_cube_scene(double x, double z, double shutter, double aperture) {
  return "instances:\n"
         "  - {shape: {kind: grid, tessellation: 8, size: [4, 4]}}\n"
         "  - {gltf: " +
         source_path("traces/assets/basic/cube/cube.gltf").string() +
         ", transform: {translation: [" + std::to_string(x) + ", 0.6, " + std::to_string(z) +
         "], scale: [0.5, 0.5, 0.5]}, velocity: [30, 0, 10]}\n"
         "camera: {position: [0, 2, 4], target: [0, 0.3, 0], width: 96, height: 54, spp: 4}\n"
         "lens: {aperture_radius: " +
         std::to_string(aperture) +
         ", focus_distance: 3}\n"
         "shutter: {open: 0, close: " +
         std::to_string(shutter) + "}\n";
}

// Scaling the shutter by 2 about its middle and the aperture by 2 is the same scene as one built
// with the shutter [0, 0.04], starting 0.01 s earlier on the path, and twice the aperture radius,
// up to the rounding of the extrapolated clip positions (a few edge samples may flip). The scene's
// instance transform is its pose at shutter open, so the wider shutter starts v · 0.01 earlier on
// the same path.
TEST(BlurScale, AScaledRunMatchesTheSceneBuiltWithTheScaledBlur) {
  TempDir dir;
  write_text(dir / "base.yaml", moving_cube_scene(-0.4, 0.0, 0.02, 0.05));
  write_text(dir / "wide.yaml", moving_cube_scene(-0.4 - 0.3, 0.0 - 0.1, 0.04, 0.1));
  const std::vector<std::string> common = {"shading.mode=ds", "cache.capacity_quads=1024"};
  auto with_scene = [&](const char* scene, std::vector<std::string> extra) {
    extra.insert(extra.end(), common.begin(), common.end());
    extra.push_back("scene=" + (dir / scene).string());
    return extra;
  };
  ASSERT_TRUE(
      run_command("configs/quick.yaml",
                  with_scene("base.yaml", {"effects.shutter_scale=2", "effects.aperture_scale=2"}),
                  dir / "scaled"));
  ASSERT_TRUE(run_command("configs/quick.yaml", with_scene("wide.yaml", {}), dir / "built"));
  ASSERT_TRUE(run_command("configs/quick.yaml", with_scene("base.yaml", {}), dir / "unscaled"));
  const auto scaled = read_json(dir / "scaled" / "stats.json");
  const auto built = read_json(dir / "built" / "stats.json");
  const auto unscaled = read_json(dir / "unscaled" / "stats.json");
  for (const char* name : {"raster.samples_covered", "shading.lookups", "shading.quads_shaded"}) {
    const double a = static_cast<double>(count(scaled, name));
    const double b = static_cast<double>(count(built, name));
    EXPECT_NEAR(a / b, 1.0, 2e-3) << name << ": scaled " << a << ", built " << b;
  }
  // The scaled run is not the unscaled one: the blurred cube's 5D bounds grow, so more tests.
  EXPECT_GT(count(scaled, "raster.sample_tests"), count(unscaled, "raster.sample_tests") * 11 / 10);
  const auto img = [&](const char* run) { return io::read_exr(dir / run / "image.exr"); };
  EXPECT_LT(io::compare_rgb(img("scaled"), img("built"), "built").rmse, 1e-4);
  EXPECT_GT(io::compare_rgb(img("scaled"), img("unscaled"), "unscaled").rmse, 1e-2);
}

}  // namespace
}  // namespace blursim::test
