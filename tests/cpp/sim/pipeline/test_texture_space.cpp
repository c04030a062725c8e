// Texture-space shading through the real `blursim run` (MODEL.md §5.8): it runs AAS's setups
// (the same primitives, spacings and vertex work, plus the band's and the Jacobian's operations),
// counts every primitive it sets up, takes the textured scenes' texture coordinates, sees the
// same lookups as DS, and gives the same statistics and image for any thread count and in cycle
// mode.
#include <gtest/gtest.h>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

const std::vector<std::string> kSmall = {"frame.width=160", "frame.height=90", "frame.spp=4",
                                         "cache.capacity_quads=64"};

TEST(TextureSpace, RunsTheAasSetupsAndShadesTheSameLookups) {
  for (const char* scene :
       {"traces/scenes/tests/motion_only.yaml", "traces/scenes/tests/defocus_only.yaml",
        "traces/scenes/courtyard.yaml"}) {
    TempDir dir;
    const auto sets = with(kSmall, {scene_set(scene)});
    ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"shading.mode=aas"}), dir / "aas"));
    ASSERT_TRUE(
        run_command("configs/quick.yaml", with(sets, {"shading.mode=texture_space"}), dir / "tss"));
    ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"shading.mode=ds"}), dir / "ds"));
    const auto a = read_json(dir / "aas" / "stats.json"), t = read_json(dir / "tss" / "stats.json"),
               d = read_json(dir / "ds" / "stats.json");
    const std::uint64_t n = count(t, "tss.primitives");
    expect_runs_the_aas_setups(t, a, n, scene);
    // The band's clipping and the Jacobian's constants: at least the 45 operations of the latter
    // beyond the AAS setup.
    EXPECT_GE(count(t, "aas.setup_ops"), count(a, "aas.setup_ops") + 45 * n) << scene;
    EXPECT_EQ(stat(t, "tss.cell_px").at("count").get<std::uint64_t>(), n) << scene;
    EXPECT_GT(stat(t, "tss.cell_px").at("mean").get<double>(), 0.0) << scene;
    EXPECT_EQ(count(t, "shading.lookups"), count(d, "shading.lookups")) << scene;
    EXPECT_EQ(count(a, "tss.primitives"), 0u) << scene;
  }
}

TEST(TextureSpace, TexturedTrianglesUseTheirTextureCoordinates) {
  TempDir dir;
  ASSERT_TRUE(run_command(
      "configs/quick.yaml",
      with(kSmall, {scene_set("traces/scenes/courtyard.yaml"), "shading.mode=texture_space"}),
      dir.path()));
  const auto t = read_json(dir / "stats.json");
  EXPECT_LT(count(t, "tss.barycentric"), count(t, "tss.primitives") / 2);
}

TEST(TextureSpace, ThreadsAndCycleModeChangeNothing) {
  TempDir dir;
  const auto sets =
      with(kSmall, {scene_set("traces/scenes/courtyard.yaml"), "shading.mode=texture_space"});
  ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"host.threads=1"}), dir / "one"));
  ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"host.threads=2"}), dir / "two"));
  ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"timing.mode=cycle"}), dir / "cycle"));
  const auto one = read_json(dir / "one" / "stats.json"),
             two = read_json(dir / "two" / "stats.json"),
             cyc = read_json(dir / "cycle" / "stats.json");
  for (const char* k :
       {"shading.lookups", "shading.quads_shaded", "shading.unique_quads", "shading.helper_lanes",
        "cache.hits", "cache.evictions", "aas.setup_ops", "tss.primitives", "tss.barycentric"}) {
    EXPECT_EQ(count(one, k), count(two, k)) << k;
    EXPECT_EQ(count(one, k), count(cyc, k)) << k;
  }
  EXPECT_EQ(stat(one, "tss.cell_px"), stat(two, "tss.cell_px"));
  EXPECT_TRUE(read_text(dir / "one" / "image.exr") == read_text(dir / "two" / "image.exr"));
  EXPECT_TRUE(read_text(dir / "one" / "image.exr") == read_text(dir / "cycle" / "image.exr"));
}

}  // namespace
}  // namespace blursim::test
