// The real `blursim run` on hard cases at 1, 4 and 64 spp (finite statistics and pixels), and
// the cache properties: LRU inclusion over a capacity sweep, sort-last units, supersampling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

// Every statistic is a finite number; only image.* (no reference image), the AAS cost per
// triangle when no triangle had an AAS setup and CPS's mean cell outside cps mode (ratios of
// nothing) may be null.
void expect_finite_stats(const nlohmann::json& node, const std::string& path, bool aas_ran,
                         bool cps_ran) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      expect_finite_stats(it.value(), path.empty() ? it.key() : path + "." + it.key(), aas_ran,
                          cps_ran);
  } else if (node.is_array()) {
    for (const auto& e : node) expect_finite_stats(e, path + "[]", aas_ran, cps_ran);
  } else if (node.is_null()) {
    const bool allowed = path.rfind("image.", 0) == 0 ||
                         (!aas_ran && path == "aas.setup_ops_per_triangle") ||
                         (!cps_ran && path == "cps.mean_cell_px");
    EXPECT_TRUE(allowed) << path << " is null";
  } else if (node.is_number_float()) {
    EXPECT_TRUE(std::isfinite(node.get<double>())) << path;
  }
}

void expect_finite_image(const std::filesystem::path& file) {
  const io::Image img = io::read_exr(file);
  ASSERT_GT(img.pixel_count(), 0u);
  for (const auto& name : img.channel_names()) {
    long bad = 0;
    for (float v : img.channel(name)) bad += std::isfinite(v) ? 0 : 1;
    EXPECT_EQ(bad, 0) << file.filename() << " channel " << name;
  }
}

struct HardCase {
  int spp, width, height;
};

class RunHardCases : public ::testing::TestWithParam<HardCase> {};

// The hard-case scene is expensive by design (an object on the lens covers the whole screen with
// every one of its triangles), so the viewport shrinks as spp grows: the suite also runs under
// AddressSanitizer.
TEST_P(RunHardCases, FiniteStatisticsAndPixels) {
  const HardCase hc = GetParam();
  for (const char* mode : {"ds", "aas", "aas_split", "cps", "texture_space"}) {
    SCOPED_TRACE(mode);
    TempDir dir;
    const std::vector<std::string> sets = {test_scene_set("hard_cases"),
                                           "frame.spp=" + std::to_string(hc.spp),
                                           "frame.width=" + std::to_string(hc.width),
                                           "frame.height=" + std::to_string(hc.height),
                                           "output.heatmap=true",
                                           "output.sample_count_map=true",
                                           std::string("shading.mode=") + mode};
    ASSERT_TRUE(run_command("configs/quick.yaml", sets, dir.path()));
    const auto j = read_json(dir / "stats.json");
    const bool aas_ran = std::string(mode) != "ds";
    if (aas_ran) {
      EXPECT_GT(count(j, "aas.primitives"), 0u);
    }
    const bool cps_ran = std::string(mode) == "cps";
    if (cps_ran) {
      EXPECT_EQ(count(j, "cps.primitives"), count(j, "aas.primitives"));
    }
    if (std::string(mode) == "texture_space") {
      EXPECT_EQ(count(j, "tss.primitives"), count(j, "aas.primitives"));
    }
    expect_finite_stats(j.at("stats"), "", aas_ran, cps_ran);
    EXPECT_GT(count(j, "raster.samples_covered"), 0u);
    EXPECT_GT(count(j, "raster.tests_by_path.5d"), 0u);
    EXPECT_EQ(count(j, "frame.spp"), static_cast<std::uint64_t>(hc.spp));
    // The invariants of MODEL.md §8.
    EXPECT_EQ(count(j, "cache.hits") + count(j, "cache.misses"), count(j, "shading.lookups"));
    EXPECT_EQ(count(j, "shading.quads_shaded"), count(j, "cache.misses"));
    EXPECT_LE(count(j, "shading.unique_quads"), count(j, "shading.quads_shaded"));
    expect_finite_image(dir / "image.exr");
    expect_finite_image(dir / "shading_heatmap.exr");
    expect_finite_image(dir / "sample_counts.exr");
  }
}

INSTANTIATE_TEST_SUITE_P(Spp, RunHardCases,
                         ::testing::Values(HardCase{1, 96, 64}, HardCase{4, 48, 32},
                                           HardCase{64, 8, 6}),
                         [](const auto& param_info) {
                           return "spp" + std::to_string(param_info.param.spp);
                         });

struct Sweep {
  std::uint64_t shaded, unique, hits, lookups;
};

Sweep run_sweep(const std::vector<std::string>& sets) {
  TempDir dir;
  std::vector<std::string> all = {test_scene_set("motion_only"), "frame.width=96",
                                  "frame.height=64", "frame.spp=4"};
  all.insert(all.end(), sets.begin(), sets.end());
  if (!run_command("configs/quick.yaml", all, dir.path())) return {};
  const auto j = read_json(dir / "stats.json");
  return {count(j, "shading.quads_shaded"), count(j, "shading.unique_quads"),
          count(j, "cache.hits"), count(j, "shading.lookups")};
}

TEST(RunCache, LargerLruCacheNeverShadesMore) {
  // LRU, fully associative, has the inclusion property: the contents of a cache of capacity C
  // are always a subset of those of capacity C' > C on the same stream, so misses only fall.
  Sweep prev{};
  bool first = true;
  for (int cap : {1, 4, 16, 64, 256, 1024, 1048576}) {
    const Sweep s = run_sweep(
        {"cache.capacity_quads=" + std::to_string(cap), "cache.ways=0", "cache.policy=lru"});
    ASSERT_GT(s.lookups, 0u);
    if (!first) {
      EXPECT_LE(s.shaded, prev.shaded) << "capacity " << cap;
      EXPECT_EQ(s.unique, prev.unique) << "the requests do not depend on the cache";
      EXPECT_EQ(s.lookups, prev.lookups);
    }
    if (cap == 1048576) {
      EXPECT_EQ(s.shaded, s.unique) << "an unbounded cache shades each quad once";
    }
    prev = s;
    first = false;
  }
}

TEST(RunCache, SortLastUnitsShadeAtLeastOneUnit) {
  // Unbounded caches: one unit shades every quad once; split over units, a quad requested from
  // tiles of two units is shaded in both.
  const std::string big = "cache.capacity_quads=1048576";
  const Sweep one = run_sweep({big, "cache.raster_units=1"});
  EXPECT_EQ(one.shaded, one.unique);
  for (const char* units : {"2", "4"}) {
    const Sweep s =
        run_sweep({big, std::string("cache.raster_units=") + units, "cache.unit_tile_px=16"});
    EXPECT_GE(s.shaded, one.shaded) << units << " units";
    EXPECT_EQ(s.unique, one.unique);
    EXPECT_EQ(s.lookups, one.lookups);
  }
  // At the default capacity too (each unit has its own cache of that capacity).
  const Sweep one_d = run_sweep({"cache.raster_units=1"});
  const Sweep four_d = run_sweep({"cache.raster_units=4", "cache.unit_tile_px=16"});
  std::printf("default capacity: 1 unit shades %llu quads, 4 units %llu\n",
              static_cast<unsigned long long>(one_d.shaded),
              static_cast<unsigned long long>(four_d.shaded));
}

TEST(RunCache, SupersampleShadesEveryPassedSample) {
  TempDir dir;
  ASSERT_TRUE(run_command("configs/quick.yaml",
                          {test_scene_set("motion_only"), "frame.width=64", "frame.height=40",
                           "shading.mode=supersample"},
                          dir.path()));
  const auto j = read_json(dir / "stats.json");
  EXPECT_EQ(count(j, "shading.invocations"), count(j, "depth.passed"));
  EXPECT_EQ(count(j, "shading.lookups"), count(j, "depth.passed"));
  EXPECT_GT(count(j, "depth.passed"), 1000u);
  expect_finite_image(dir / "image.exr");
}

}  // namespace
}  // namespace blursim::test
