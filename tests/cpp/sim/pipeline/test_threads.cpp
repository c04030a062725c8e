// Every statistic and output file of a run is the same for any host thread count (run
// --threads): only order-independent work is shared out (sim/kernel/threads.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

class Threads : public ::testing::TestWithParam<const char*> {};

TEST_P(Threads, OneTwoAndSevenThreadsGiveTheSameRun) {
  const test::TempDir dir;
  const std::string base = std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q " +
                           GetParam() +
                           " --set output.heatmap=true --set output.sample_count_map=true "
                           "--set output.cache_trace=true";
  for (const char* n : {"1", "2", "7"}) {
    const auto r =
        test::run_blursim(base + " --threads " + n + " --out '" + (dir / n).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const nlohmann::json one = model_stats(dir / "1");
  for (const char* n : {"2", "7"}) {
    EXPECT_EQ(model_stats(dir / n), one) << n << " threads";
    for (const char* file :
         {"image.exr", "shading_heatmap.exr", "sample_counts.exr", "cache_trace.csv"}) {
      EXPECT_EQ(test::read_text(dir / n / file), test::read_text(dir / "1" / file))
          << file << " with " << n << " threads";
    }
    const nlohmann::json all = nlohmann::json::parse(test::read_text(dir / n / "stats.json"));
    EXPECT_EQ(all["stats"]["sim"]["threads"], std::stoi(n));
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, Threads,
                         ::testing::Values("--set shading.mode=ds", "--set shading.mode=aas",
                                           "--set shading.mode=supersample",
                                           "--set timing.mode=cycle"));

}  // namespace
}  // namespace blursim::pipeline
