// raster.edge_bounds (the edge planes of models/raster/bounds.hpp) only skips samples that
// cannot be covered: with it on, every image, heat map, cache trace and statistic is the run's
// without it, except the counts of tests and skips (raster.sample_tests, samples_skipped,
// tests_by_path, ste), the cycle estimate that charges the tests, and the host's own (sim.*).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "pipeline_support.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::pipeline {
namespace {

// The statistics raster.edge_bounds may change, removed.
nlohmann::json unaffected(nlohmann::json stats) {
  stats.erase("sim");
  stats.erase("cycles");
  for (const char* key : {"sample_tests", "samples_skipped", "tests_by_path", "ste"})
    stats["raster"].erase(key);
  return stats;
}

class EdgeBounds : public ::testing::TestWithParam<const char*> {};

TEST_P(EdgeBounds, SkipOnlySamplesThatCannotBeCovered) {
  const test::TempDir dir;
  // A moving background, a small moving quad, a moving finely tessellated grid and a static
  // plane, all out of focus: every test path.
  test::write_text(dir / "scene.yaml", R"(instances:
  - {shape: {kind: plane, size: [40, 40]}, velocity: [1, 0, 0],
     transform: {translation: [0, 0, -1], rotation: [90, 0, 0]}}
  - {shape: {kind: plane, size: [2, 2]}, velocity: [0, 0.5, 0],
     transform: {translation: [0, 0, 2.5], rotation: [90, 0, 0]}}
  - {shape: {kind: grid, tessellation: 24, size: [3, 3]}, velocity: [2, 1, 0],
     transform: {translation: [0, 0, 1], rotation: [70, 0, 20]}}
  - {shape: {kind: plane, size: [1, 1]},
     transform: {translation: [1, 0.5, 2], rotation: [80, 10, 0]}}
camera: {position: [0, 0, 4], target: [0, 0, 0], width: 128, height: 72, spp: 16}
lens: {aperture_radius: 0.1, focus_distance: 4}
)");
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR +
                           "/configs/quick.yaml -q --set scene='" + (dir / "scene.yaml").string() +
                           "' --set frame.width=128 --set frame.height=72 --set frame.spp=16 "
                           "--set output.heatmap=true --set output.cache_trace=true " +
                           GetParam();
  for (const char* on : {"false", "true"}) {
    const auto r = test::run_blursim(base + " --set raster.edge_bounds=" + on + " --out '" +
                                     (dir / on).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const nlohmann::json off = test::read_json(dir / "false" / "stats.json")["stats"];
  const nlohmann::json on = test::read_json(dir / "true" / "stats.json")["stats"];
  EXPECT_EQ(unaffected(on), unaffected(off));
  for (const char* file : {"image.exr", "shading_heatmap.exr", "cache_trace.csv"}) {
    EXPECT_TRUE(test::read_text(dir / "true" / file) == test::read_text(dir / "false" / file))
        << file << " differs";
  }
  // Fewer tests for the same covered samples.
  const double tests_off = off["raster"]["sample_tests"].get<double>();
  const double tests_on = on["raster"]["sample_tests"].get<double>();
  EXPECT_LT(tests_on, 0.98 * tests_off);
  EXPECT_GT(on["raster"]["ste"].get<double>(), off["raster"]["ste"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Modes, EdgeBounds,
                         ::testing::Values("--set shading.mode=ds", "--set shading.mode=aas",
                                           "--set shading.mode=supersample"));

}  // namespace
}  // namespace blursim::pipeline
