// Every statistic and output file of a run is the same for any host thread count (run
// --threads): only order-independent work is shared out (sim/kernel/threads.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "tests/cpp/support/command.hpp"

namespace blursim::pipeline {
namespace {

// stats.json without what measures the host (wall time, memory, the thread count itself).
nlohmann::json model_stats(const std::filesystem::path& folder) {
  nlohmann::json stats = nlohmann::json::parse(test::read_text(folder / "stats.json"))["stats"];
  stats.erase("sim");
  return stats;
}

// Runs `base` with each thread count into dir/<count> and expects the statistics and `files` of
// every run to equal the first's, and sim.threads to be the count asked for.
void expect_same_runs(const std::filesystem::path& dir, const std::string& base,
                      std::initializer_list<const char*> counts,
                      std::initializer_list<const char*> files) {
  for (const char* n : counts) {
    const auto r =
        test::run_blursim(base + " --threads " + n + " --out '" + (dir / n).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::filesystem::path first = dir / *counts.begin();
  const nlohmann::json reference = model_stats(first);
  for (const char* n : counts) {
    EXPECT_EQ(model_stats(dir / n), reference) << n << " threads";
    for (const char* file : files)
      EXPECT_EQ(test::read_text(dir / n / file), test::read_text(first / file))
          << file << " with " << n << " threads";
    const nlohmann::json all = nlohmann::json::parse(test::read_text(dir / n / "stats.json"));
    EXPECT_EQ(all["stats"]["sim"]["threads"], std::stoi(n));
  }
}

class Threads : public ::testing::TestWithParam<const char*> {};

TEST_P(Threads, OneTwoAndSevenThreadsGiveTheSameRun) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q " +
                           GetParam() +
                           " --set output.heatmap=true --set output.sample_count_map=true "
                           "--set output.cache_trace=true";
  expect_same_runs(dir.path(), base, {"1", "2", "7"},
                   {"image.exr", "shading_heatmap.exr", "sample_counts.exr", "cache_trace.csv"});
}

// host.threads sets the thread count when run --threads is not given; --threads overrides it.
TEST(HostThreads, TheConfigKeyAppliesAndTheFlagOverridesIt) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q ";
  const auto threads = [&](const std::string& args, const char* name) {
    const auto r = test::run_blursim(base + args + " --out '" + (dir / name).string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(
               test::read_text(dir / name / "stats.json"))["stats"]["sim"]["threads"]
        .get<int>();
  };
  EXPECT_EQ(threads("--set host.threads=3", "config"), 3);
  EXPECT_EQ(threads("--set host.threads=3 --threads 2", "flag"), 2);
}

// More triangles than the raster loop sets up at once (512 per chunk), and a screen-filling
// plane whose tiles hold more samples than one chunk covers (2^19), so that it is split across
// chunks; motion and defocus on every triangle.
class ChunkedThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(ChunkedThreads, ChunkedAndSplitTrianglesGiveTheSameRun) {
  const test::TempDir dir;
  test::write_text(dir / "scene.yaml", R"(instances:
  - {shape: {kind: plane, size: [40, 40]}, velocity: [1, 0, 0],
     transform: {translation: [0, 0, -1], rotation: [90, 0, 0]}}
  - {shape: {kind: plane, size: [2, 2]}, velocity: [0, 0.5, 0],
     transform: {translation: [0, 0, 2.5], rotation: [90, 0, 0]}}
  - {shape: {kind: grid, tessellation: 24, size: [3, 3]}, velocity: [2, 0, 0],
     transform: {translation: [0, 0, 1], rotation: [90, 0, 0]}}
camera: {position: [0, 0, 4], target: [0, 0, 0], width: 128, height: 72, spp: 64}
lens: {aperture_radius: 0.1, focus_distance: 4}
)");
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q " +
                           GetParam() + " --set scene='" + (dir / "scene.yaml").string() +
                           "' --set frame.width=128 --set frame.height=72 --set frame.spp=64 "
                           "--set output.heatmap=true --set output.cache_trace=true";
  expect_same_runs(dir.path(), base, {"1", "2", "3"},
                   {"image.exr", "shading_heatmap.exr", "cache_trace.csv"});
  const nlohmann::json one = model_stats(dir / "1");
  EXPECT_GT(one["raster"]["triangles"].get<double>(), 2 * 512.0);
  EXPECT_GT(one["raster"]["tests_by_path"]["5d"].get<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Modes, Threads,
                         ::testing::Values("--set shading.mode=ds", "--set shading.mode=aas",
                                           "--set shading.mode=supersample",
                                           "--set timing.mode=cycle"));
INSTANTIATE_TEST_SUITE_P(Modes, ChunkedThreads,
                         ::testing::Values("--set shading.mode=aas", "--set timing.mode=cycle"));

}  // namespace
}  // namespace blursim::pipeline
