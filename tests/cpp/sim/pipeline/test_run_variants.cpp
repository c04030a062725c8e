// run --variants (sim/pipeline/functional_pipeline.hpp, RunVariant): runs that differ only in
// their memoization caches and shading, shaded alongside one rasterization, give exactly what
// runs of their own give: every statistic but the host's (sim.*), image, heat map, cache trace
// and resolved config. And what cannot share a rasterization is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::pipeline {
namespace {

namespace fs = std::filesystem;
using test::with;

nlohmann::json stats_of(const fs::path& folder) {
  return nlohmann::json::parse(test::read_text(folder / "stats.json"));
}

std::string sets_argument(const std::vector<std::string>& sets) {
  std::string out;
  for (const std::string& s : sets) out += " --set '" + s + "'";
  return out;
}

// Writes the variants file: one entry per extra list of sets, each on top of `common`.
fs::path write_variants(const fs::path& dir, const std::vector<std::string>& common,
                        const std::vector<std::vector<std::string>>& extras) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < extras.size(); ++i) {
    std::vector<std::string> sets = common;
    sets.insert(sets.end(), extras[i].begin(), extras[i].end());
    list.push_back({{"out", (dir / ("variant" + std::to_string(i))).string()}, {"set", sets}});
  }
  test::write_text(dir / "variants.json", list.dump());
  return dir / "variants.json";
}

// A variant without colours of its own gets a copy of the main run's image and sample-count map:
// byte for byte what its run alone writes.
const char* const kFiles[] = {"image.exr", "shading_heatmap.exr", "sample_counts.exr",
                              "cache_trace.csv", "config.resolved.yaml"};

// Runs `common` with `extras[0]` as the main run and the rest as its variants, then each alone,
// and expects every pair to agree. Returns the folders of the grouped runs.
std::vector<fs::path> expect_variants_match_lone_runs(
    const fs::path& dir, const std::vector<std::string>& common,
    const std::vector<std::vector<std::string>>& extras) {
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q";
  std::vector<std::vector<std::string>> rest(extras.begin() + 1, extras.end());
  const fs::path variants = write_variants(dir, common, rest);
  std::vector<std::string> main_sets = common;
  main_sets.insert(main_sets.end(), extras[0].begin(), extras[0].end());
  const auto grouped =
      test::run_blursim(base + sets_argument(main_sets) + " --out '" + (dir / "main").string() +
                        "' --variants '" + variants.string() + "'");
  EXPECT_EQ(grouped.exit_code, 0) << grouped.err;
  std::vector<fs::path> folders = {dir / "main"};
  for (std::size_t i = 0; i < rest.size(); ++i)
    folders.push_back(dir / ("variant" + std::to_string(i)));
  for (std::size_t i = 0; i < extras.size(); ++i) {
    std::vector<std::string> sets = common;
    sets.insert(sets.end(), extras[i].begin(), extras[i].end());
    const fs::path alone = dir / ("alone" + std::to_string(i));
    const auto r =
        test::run_blursim(base + sets_argument(sets) + " --out '" + alone.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json a = stats_of(folders[i]), b = stats_of(alone);
    EXPECT_EQ(a["stats"]["sim"]["runs_in_process"], extras.size());
    EXPECT_EQ(b["stats"]["sim"]["runs_in_process"], 1);
    a["stats"].erase("sim");
    b["stats"].erase("sim");
    EXPECT_EQ(a["stats"], b["stats"]) << folders[i];
    EXPECT_EQ(a["provenance"]["config_hash"], b["provenance"]["config_hash"]);
    for (const char* file : kFiles)
      EXPECT_TRUE(test::read_text(folders[i] / file) == test::read_text(alone / file))
          << file << " of " << folders[i] << " differs from its run alone";
  }
  return folders;
}

const std::vector<std::string> kOutputs = {"output.heatmap=true", "output.cache_trace=true",
                                           "output.sample_count_map=true"};

// Motion, defocus and several raster units: every test path, units sharing tiles.
TEST(CacheVariants, GiveWhatTheirOwnRunsGiveWithMotionDefocusAndUnits) {
  for (const char* mode :
       {"shading.mode=ds", "shading.mode=aas", "shading.mode=aas raster.bin_rows=16"}) {
    const test::TempDir dir;
    test::write_text(dir / "scene.yaml", R"(instances:
  - {shape: {kind: grid, tessellation: 12, size: [3, 3]}, velocity: [1.5, 0, 0],
     transform: {translation: [0, 0, 1], rotation: [90, 0, 0]}}
  - {shape: {kind: plane, size: [20, 20]}, transform: {translation: [0, 0, -1], rotation: [90, 0, 0]}}
camera: {position: [0, 0, 4], target: [0, 0, 0], width: 96, height: 64, spp: 8}
lens: {aperture_radius: 0.08, focus_distance: 4}
)");
    std::vector<std::string> sets = {"scene=" + (dir / "scene.yaml").string(),
                                     "cache.raster_units=2", "cache.unit_tile_px=16"};
    const std::string modes = mode;
    for (std::size_t at = 0, end = 0; at < modes.size(); at = end + 1) {
      end = std::min(modes.find(' ', at), modes.size());
      sets.push_back(modes.substr(at, end - at));
    }
    const auto common = with(kOutputs, sets);
    // The fully associative LRU variants (8, 32, 8 again as 8 ways of 8, 1000) are one stack
    // (ShadingMapper::stacked), the others caches of their own.
    expect_variants_match_lone_runs(dir.path(), common,
                                    {{"cache.capacity_quads=256"},
                                     {"cache.capacity_quads=8"},
                                     {"cache.capacity_quads=64", "cache.ways=4"},
                                     {"cache.capacity_quads=32"},
                                     {"cache.capacity_quads=8", "cache.ways=8"},
                                     {"cache.capacity_quads=1000"},
                                     {"cache.capacity_quads=4096", "cache.policy=fifo"}});
  }
}

// A sequence whose variants flush or carry their caches between frames: the carrying LRU ones
// share stacks kept over the frames, the flushing ones caches of their own. Without a cache
// trace, the stacked variants only count their lookups (ShadingMapper::counts_only), their
// observers told them in bulk.
TEST(CacheVariants, GiveWhatTheirOwnRunsGiveOverASequence) {
  const test::TempDir dir;
  test::write_text(dir / "scene.yaml", R"(frames: 3
frame_rate: 24
instances:
  - {shape: {kind: grid, tessellation: 10, size: [3, 3]}, velocity: [2, 0.5, 0],
     transform: {translation: [0, 0, 1], rotation: [90, 0, 0]}}
  - {shape: {kind: plane, size: [20, 20]}, transform: {translation: [0, 0, -1], rotation: [90, 0, 0]}}
camera: {position: [0, 0, 4], position_close: [0.1, 0, 4], target: [0, 0, 0], width: 64,
         height: 48, spp: 4}
)");
  const std::vector<std::string> common = {"output.heatmap=true", "output.sample_count_map=true",
                                           "scene=" + (dir / "scene.yaml").string(),
                                           "shading.mode=aas", "cache.raster_units=2"};
  expect_variants_match_lone_runs(dir.path(), common,
                                  {{"cache.capacity_quads=64"},
                                   {"cache.capacity_quads=16", "cache.across_frames=carry"},
                                   {"cache.capacity_quads=512", "cache.across_frames=carry"},
                                   {"cache.capacity_quads=16"},
                                   {"cache.capacity_quads=128", "cache.across_frames=carry"}});
}

// A ground plane through the camera's near plane has no shading space: its quads take the
// colour of the sample that missed, so a one-quad cache changes the image, and the variant
// must resolve its own (in binned rendering, from the first band where its colours differ): with
// the 1-px box only the rows its differing samples reach (VariantResolve), with a wider filter
// every row.
// Stacked variants (1 and 3 quads) keep their colours in the slots of the stack they share.
class CacheVariantColours : public ::testing::TestWithParam<const char*> {};

TEST_P(CacheVariantColours, AVariantWhoseColoursDependOnItsCacheHasItsOwnImage) {
  const test::TempDir dir;
  test::write_text(dir / "scene.yaml", R"(instances:
  - {shape: {kind: grid, tessellation: 2, size: [40, 40]},
     material: {shader: pattern, pattern_frequency: 400}, transform: {translation: [0, -0.3, 0]}}
camera: {position: [0, 0, 4], target: [0, -1, 0], width: 96, height: 64, spp: 4}
)");
  const auto common = with(kOutputs, {"scene=" + (dir / "scene.yaml").string(), GetParam()});
  const auto folders = expect_variants_match_lone_runs(
      dir.path(), common,
      {{"cache.capacity_quads=4096"}, {"cache.capacity_quads=1"}, {"cache.capacity_quads=3"}});
  EXPECT_GT(stats_of(folders[0])["stats"]["shading"]["ref_fallbacks"].template get<int>(), 0);
  EXPECT_FALSE(test::read_text(folders[0] / "image.exr") ==
               test::read_text(folders[1] / "image.exr"))
      << "the scene no longer makes a colour depend on the cache: the test tests nothing";
}

// Layers drawn back to front, each nearer than the last: later triangles cover samples that
// earlier ones shaded. A run alone defers the shading of its missed quads to all threads and
// writes its colours later (ShadingMapper::shade_into); one with variants shades in order as it
// goes. Both must give every sample its last colour, also in bins, where a triangle's later
// visits find its quads cached while the samples that earlier triangles shaded wait.
TEST_P(CacheVariantColours, DeferredShadingKeepsTheLastColourOfEverySample) {
  const test::TempDir dir;
  test::write_text(dir / "scene.yaml", R"(instances:
  - {shape: {kind: plane, size: [6, 6]}, velocity: [0.5, 0, 0],
     material: {shader: pattern, pattern_frequency: 40}, transform: {translation: [0, 0, -1], rotation: [90, 0, 0]}}
  - {shape: {kind: grid, tessellation: 6, size: [3, 3]}, velocity: [-0.5, 0.2, 0],
     material: {shader: pattern, pattern_frequency: 20}, transform: {translation: [0.3, 0, 0], rotation: [90, 0, 0]}}
  - {shape: {kind: grid, tessellation: 4, size: [2, 2]}, velocity: [0.3, -0.4, 0],
     material: {shader: pattern, pattern_frequency: 30}, transform: {translation: [-0.2, 0.1, 1], rotation: [90, 0, 0]}}
camera: {position: [0, 0, 4], target: [0, 0, 0], width: 64, height: 48, spp: 8}
lens: {aperture_radius: 0.05, focus_distance: 4}
)");
  const auto common = with(kOutputs, {"scene=" + (dir / "scene.yaml").string(), GetParam()});
  expect_variants_match_lone_runs(dir.path(), common,
                                  {{"cache.capacity_quads=1024"}, {"cache.capacity_quads=16"}});
}

INSTANTIATE_TEST_SUITE_P(Rendering, CacheVariantColours,
                         ::testing::Values("raster.bin_rows=0", "raster.bin_rows=8",
                                           "resolve.radius=1.5"));

// Runs that differ in their shading too: each mode leads a shading group of its own, with the
// runs that shade alike as its cache variants (their stacks per group), so the frame is
// rasterized once for ten runs in seven shading groups (six modes, and DS at a coarser spacing).
// Motion, defocus, a ground through the near plane (no shading space: colours that depend on the
// cache) and two raster units; immediate and binned rendering; the main run a DS or a
// supersampled one.
class ShadingVariants : public ::testing::TestWithParam<const char*> {};

TEST_P(ShadingVariants, GiveWhatTheirOwnRunsGive) {
  const test::TempDir dir;
  test::write_text(dir / "scene.yaml", R"(frames: 2
frame_rate: 24
instances:
  - {shape: {kind: grid, tessellation: 10, size: [3, 3]}, velocity: [1.5, 0.3, 0],
     material: {shader: pattern, pattern_frequency: 20},
     transform: {translation: [0, 0, 1], rotation: [90, 0, 0]}}
  - {shape: {kind: grid, tessellation: 2, size: [40, 40]},
     material: {shader: pattern, pattern_frequency: 300}, transform: {translation: [0, -0.8, 0]}}
camera: {position: [0, 0, 4], target: [0, -0.5, 0], width: 80, height: 56, spp: 4}
lens: {aperture_radius: 0.06, focus_distance: 4}
)");
  std::vector<std::string> sets = {"scene=" + (dir / "scene.yaml").string(), "cache.raster_units=2",
                                   "cache.unit_tile_px=16", "cache.across_frames=carry"};
  const std::string params = GetParam();
  for (std::size_t at = 0, end = 0; at < params.size(); at = end + 1) {
    end = std::min(params.find(' ', at), params.size());
    if (params.compare(at, 6, "first=") != 0) sets.push_back(params.substr(at, end - at));
  }
  const auto folders = expect_variants_match_lone_runs(
      dir.path(), with(kOutputs, sets),
      {{params.find("first=supersample") != std::string::npos ? "shading.mode=supersample"
                                                              : "shading.mode=ds"},
       {"shading.mode=aas", "cache.capacity_quads=64"},
       {"shading.mode=ds", "cache.capacity_quads=16"},
       {"shading.mode=aas", "cache.capacity_quads=8"},
       {"shading.mode=aas", "cache.capacity_quads=256", "cache.across_frames=flush"},
       {"shading.mode=texture_space", "cache.capacity_quads=64"},
       {"shading.mode=cps", "cache.capacity_quads=64"},
       {"shading.mode=ds", "shading.ds_spacing=2", "cache.capacity_quads=32"},
       {"shading.mode=aas_split", "cache.capacity_quads=64", "aas.split_px=8"},
       {params.find("first=supersample") != std::string::npos ? "shading.mode=ds"
                                                              : "shading.mode=supersample"}});
  EXPECT_GT(stats_of(folders[0])["stats"]["shading"]["ref_fallbacks"].template get<int>(), 0)
      << "no triangle lacks a shading space: the cache-dependent colours go untested";
}

INSTANTIATE_TEST_SUITE_P(Rendering, ShadingVariants,
                         ::testing::Values("raster.bin_rows=0", "raster.bin_rows=16",
                                           "raster.bin_rows=0 first=supersample"));

TEST(CacheVariants, WhatCannotShareARasterizationIsRefused) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q";
  const auto refused = [&](const std::string& main_sets, const std::string& file_text) {
    test::write_text(dir / "v.json", file_text);
    const auto r = test::run_blursim(base + main_sets + " --out '" + (dir / "m").string() +
                                     "' --variants '" + (dir / "v.json").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << file_text;
    return r.err;
  };
  const std::string out = (dir / "v").string();
  EXPECT_NE(refused("", R"([{"out": ")" + out + R"(", "set": ["frame.spp=8"]}])")
                .find("entry 0 (" + out + ") cannot share this run's rasterization"),
            std::string::npos);
  EXPECT_NE(refused("", R"([{"out": ")" + out + R"(", "set": ["frame.spp=8"]}])").find("spp"),
            std::string::npos);
  EXPECT_NE(refused(" --set timing.mode=cycle",
                    R"([{"out": ")" + out + R"(", "set": ["timing.mode=cycle"]}])")
                .find("timing.mode is cycle"),
            std::string::npos);
  // Two supersampled runs that shade alike are one run.
  EXPECT_NE(refused(" --set shading.mode=supersample",
                    R"([{"out": ")" + out + R"(", "set": ["shading.mode=supersample"]}])")
                .find("is supersampled as this run is, and supersampling has no cache to vary"),
            std::string::npos);
  // shading.t_ref moves the samples of a frame without motion: not a shading variant.
  EXPECT_NE(refused("", R"([{"out": ")" + out + R"(", "set": ["shading.t_ref=0.25"]}])")
                .find("its shading (shading.mode, shading.ds_spacing, aas.*): shading: '  t_ref"),
            std::string::npos);
  EXPECT_NE(refused("", "[{\"out\": 3}]").find("has no \"out\" folder"), std::string::npos);
  EXPECT_NE(refused("", "{not json").find("not JSON"), std::string::npos);
  EXPECT_NE(refused("", R"([{"out": "x", "sets": []}])").find("unknown key \"sets\""),
            std::string::npos);
  const auto missing = test::run_blursim(base + " --out '" + (dir / "m").string() +
                                         "' --variants '" + (dir / "absent.json").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.json: cannot read the file"), std::string::npos)
      << missing.err;
}

}  // namespace
}  // namespace blursim::pipeline
