// Every statistic and output file of a run is the same for any host thread count (run
// --threads: only order-independent work is shared out, sim/kernel/threads.hpp) and for every
// vectorised path (run --isa: the same float operations on each, models/common/isa.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "models/common/isa.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::pipeline {
namespace {

// stats.json without what measures the host (wall time, memory, the thread count).
nlohmann::json model_stats(const std::filesystem::path& folder) {
  nlohmann::json stats = nlohmann::json::parse(test::read_text(folder / "stats.json"))["stats"];
  stats.erase("sim");
  return stats;
}

nlohmann::json stats_json(const std::filesystem::path& folder) {
  return nlohmann::json::parse(test::read_text(folder / "stats.json"));
}

// Runs `base` with `option` set to each of `values` into dir/<value> and expects the statistics
// and `files` of every run to equal the first's.
void expect_same_runs(const std::filesystem::path& dir, const std::string& base,
                      const std::string& option, const std::vector<std::string>& values,
                      std::initializer_list<const char*> files) {
  for (const std::string& n : values) {
    const auto r =
        test::run_blursim(base + " " + option + " " + n + " --out '" + (dir / n).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::filesystem::path first = dir / values.front();
  const nlohmann::json reference = model_stats(first);
  for (const std::string& n : values) {
    EXPECT_EQ(model_stats(dir / n), reference) << option << " " << n;
    for (const char* file : files) {
      // Not EXPECT_EQ: gtest would print a line diff of two large files (quadratic memory).
      const std::string got = test::read_text(dir / n / file);
      const std::string want = test::read_text(first / file);
      const auto [at, _] = std::mismatch(got.begin(), got.end(), want.begin(), want.end());
      EXPECT_TRUE(got == want) << file << " with " << option << " " << n << " differs from "
                               << values.front() << "'s at byte " << (at - got.begin()) << " of "
                               << got.size() << " (" << want.size() << ")";
    }
  }
}

void expect_same_for_threads(const std::filesystem::path& dir, const std::string& base,
                             const std::vector<std::string>& counts,
                             std::initializer_list<const char*> files) {
  expect_same_runs(dir, base, "--threads", counts, files);
  for (const std::string& n : counts)
    EXPECT_EQ(stats_json(dir / n)["stats"]["sim"]["threads"], std::stoi(n));
}

class Threads : public ::testing::TestWithParam<const char*> {};

TEST_P(Threads, OneTwoAndSevenThreadsGiveTheSameRun) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q " +
                           GetParam() +
                           " --set output.heatmap=true --set output.sample_count_map=true "
                           "--set output.cache_trace=true";
  expect_same_for_threads(
      dir.path(), base, {"1", "2", "7"},
      {"image.exr", "shading_heatmap.exr", "sample_counts.exr", "cache_trace.csv"});
}

// host.threads sets the thread count when run --threads is not given; --threads overrides it.
TEST(HostThreads, TheConfigKeyAppliesAndTheFlagOverridesIt) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q ";
  const auto threads = [&](const std::string& args, const char* name) {
    const auto r = test::run_blursim(base + args + " --out '" + (dir / name).string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return stats_json(dir / name)["stats"]["sim"]["threads"].get<int>();
  };
  EXPECT_EQ(threads("--set host.threads=3", "config"), 3);
  EXPECT_EQ(threads("--set host.threads=3 --threads 2", "flag"), 2);
}

// More triangles than the raster loop sets up at once (512 per chunk), and a screen-filling
// plane whose tiles hold more samples than one chunk covers (2^19), so that it is split across
// chunks; motion and defocus on every triangle. Returns the arguments that run it.
std::string write_chunked_scene(const test::TempDir& dir) {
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
  return std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q --set scene='" +
         (dir / "scene.yaml").string() +
         "' --set frame.width=128 --set frame.height=72 --set frame.spp=64 "
         "--set output.heatmap=true --set output.cache_trace=true ";
}

class ChunkedThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(ChunkedThreads, ChunkedAndSplitTrianglesGiveTheSameRun) {
  const test::TempDir dir;
  const std::string base = write_chunked_scene(dir) + GetParam();
  expect_same_for_threads(dir.path(), base, {"1", "2", "3"},
                          {"image.exr", "shading_heatmap.exr", "cache_trace.csv"});
  const nlohmann::json one = model_stats(dir / "1");
  EXPECT_GT(one["raster"]["triangles"].get<double>(), 2 * 512.0);
  EXPECT_GT(one["raster"]["tests_by_path"]["5d"].get<double>(), 0.0);
}

// The vectorised paths (SSE2, AVX, AVX2, AVX-512: the batch coverage test, the skip test, the
// pattern's hash and lens warp) on a scene that takes every test path, in every mode; the ones this
// CPU lacks are skipped, since asking for them runs the CPU's widest.
class IsaPaths : public ::testing::TestWithParam<const char*> {};

TEST_P(IsaPaths, EveryVectorisedPathGivesTheSameRun) {
  std::vector<std::string> paths;
  for (const Isa isa : kAllIsas)
    if (isa <= detected_isa()) paths.emplace_back(isa_name(isa));
  if (paths.size() < 2) GTEST_SKIP() << "this CPU has only SSE2";
  const test::TempDir dir;
  expect_same_runs(dir.path(), write_chunked_scene(dir) + GetParam(), "--isa", paths,
                   {"image.exr", "shading_heatmap.exr", "cache_trace.csv"});
  for (const std::string& isa : paths) EXPECT_EQ(stats_json(dir / isa)["provenance"]["isa"], isa);
}

TEST(IsaPaths, AnUnknownPathIsRefused) {
  const test::TempDir dir;
  const auto r =
      test::run_blursim(std::string("run ") + BLURSIM_SOURCE_DIR +
                        "/configs/quick.yaml -q --isa neon --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("neon"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Modes, Threads,
                         ::testing::Values("--set shading.mode=ds", "--set shading.mode=aas",
                                           "--set shading.mode=supersample",
                                           "--set timing.mode=cycle"));
INSTANTIATE_TEST_SUITE_P(Modes, ChunkedThreads,
                         ::testing::Values("--set shading.mode=aas", "--set timing.mode=cycle"));
INSTANTIATE_TEST_SUITE_P(Modes, IsaPaths,
                         ::testing::Values("--set shading.mode=ds", "--set shading.mode=aas",
                                           "--set shading.mode=supersample",
                                           "--set timing.mode=cycle --set shading.mode=ds"));

}  // namespace
}  // namespace blursim::pipeline
