// Coarse pixel shading through the real `blursim run` (MODEL.md §5.7): without blur it shades
// exactly as DS, image and all; with blur it runs AAS's setups (the same primitives, spacings and
// vertex work, plus 12–14 operations a primitive for the rate), its rates add up, and it shades
// no finer than DS.
#include <gtest/gtest.h>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

const std::vector<std::string> kSmall = {"frame.width=96", "frame.height=64", "frame.spp=4",
                                         "cache.capacity_quads=64"};

const char* const kRates[] = {"cps.rate_1x1", "cps.rate_1x2", "cps.rate_2x1", "cps.rate_2x2",
                              "cps.rate_2x4", "cps.rate_4x2", "cps.rate_4x4"};

TEST(Cps, WithoutBlurItShadesExactlyAsDs) {
  TempDir dir;
  ASSERT_TRUE(run_command("configs/quick.yaml", with(kSmall, {"shading.mode=ds"}), dir / "ds"));
  ASSERT_TRUE(run_command("configs/quick.yaml", with(kSmall, {"shading.mode=cps"}), dir / "cps"));
  const auto d = read_json(dir / "ds" / "stats.json"), c = read_json(dir / "cps" / "stats.json");
  EXPECT_GT(count(c, "cps.primitives"), 0u);
  EXPECT_EQ(count(c, "cps.rate_1x1"), count(c, "cps.primitives"));
  EXPECT_EQ(stat(c, "cps.mean_cell_px").get<double>(), 1.0);
  for (const char* k : {"shading.lookups", "shading.quads_shaded", "shading.unique_quads",
                        "shading.helper_lanes", "cache.hits", "cache.misses", "cache.evictions"})
    EXPECT_EQ(count(c, k), count(d, k)) << k;
  EXPECT_TRUE(read_text(dir / "cps" / "image.exr") == read_text(dir / "ds" / "image.exr"));
  // DS runs no setup and counts no rate.
  EXPECT_EQ(count(d, "cps.primitives"), 0u);
  EXPECT_TRUE(stat(d, "cps.mean_cell_px").is_null());
}

TEST(Cps, RunsTheAasSetupsAndChoosesRatesFromThem) {
  // At 320x180, where each scene's blur is wide enough for coarse rates.
  for (const char* scene :
       {"traces/scenes/tests/motion_only.yaml", "traces/scenes/tests/defocus_only.yaml",
        "traces/scenes/courtyard.yaml"}) {
    TempDir dir;
    const auto sets = with(kSmall, {scene_set(scene), "frame.width=320", "frame.height=180"});
    ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"shading.mode=aas"}), dir / "aas"));
    ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"shading.mode=cps"}), dir / "cps"));
    ASSERT_TRUE(run_command("configs/quick.yaml", with(sets, {"shading.mode=ds"}), dir / "ds"));
    const auto a = read_json(dir / "aas" / "stats.json"), c = read_json(dir / "cps" / "stats.json"),
               d = read_json(dir / "ds" / "stats.json");
    const std::uint64_t n = count(c, "cps.primitives");
    expect_runs_the_aas_setups(c, a, n, scene);
    const std::uint64_t extra = count(c, "aas.setup_ops") - count(a, "aas.setup_ops");
    EXPECT_GE(extra, 12 * n) << scene;
    EXPECT_LE(extra, 14 * n) << scene;
    std::uint64_t sum = 0, coarse = 0;
    for (const char* r : kRates) sum += count(c, r);
    coarse = n - count(c, "cps.rate_1x1");
    EXPECT_EQ(sum, n) << scene;
    EXPECT_GT(coarse, 0u) << scene << ": some primitive is blurred enough for a coarse rate";
    // Coarser cells, never finer: no more distinct quads than DS on the same lookups.
    EXPECT_EQ(count(c, "shading.lookups"), count(d, "shading.lookups")) << scene;
    EXPECT_LE(count(c, "shading.unique_quads"), count(d, "shading.unique_quads")) << scene;
  }
}

}  // namespace
}  // namespace blursim::test
