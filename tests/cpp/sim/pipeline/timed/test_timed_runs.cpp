// The real `blursim run` in cycle and functional mode on each bundled scene at 160×90, 4 spp,
// with the default cache: the same functional statistics and the same image; a timed run's
// statistics are complete, deterministic to the byte (stats.json minus provenance and wall-clock
// values), and their cycles are at least the estimate.
#include <gtest/gtest.h>

#include <map>

#include "tests/cpp/support/command.hpp"
#include "timing_support.hpp"

namespace blursim::test {
namespace {

// Statistics that measure the simulator, not the simulated frame.
bool wall_clock(const std::string& name) {
  return name == "sim.wall_seconds" || name == "sim.peak_rss_bytes" ||
         name == "sim.samples_per_second" || name == "sim.cycles_per_second";
}

std::map<std::string, nlohmann::json> flat_stats(const nlohmann::json& j) {
  std::vector<std::pair<std::string, nlohmann::json>> v;
  flatten(j.at("stats"), "", v);
  return {v.begin(), v.end()};
}

// 160×90, 4 spp; subd (380k triangles) at 96×54 to keep the suite fast under AddressSanitizer.
std::vector<std::string> small(const std::string& scene, const char* mode) {
  const bool heavy = scene == "subd";
  return {"scene=" + source_path("traces/scenes/" + scene + ".yaml").string(),
          heavy ? "frame.width=96" : "frame.width=160",
          heavy ? "frame.height=54" : "frame.height=90", "frame.spp=4",
          std::string("timing.mode=") + mode};
}

class BundledScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledScene, CycleModeKeepsFunctionalStatisticsAndImage) {
  TempDir dir;
  ASSERT_TRUE(run_command("configs/base.yaml", small(GetParam(), "functional"), dir / "f"));
  ASSERT_TRUE(run_command("configs/base.yaml", small(GetParam(), "cycle"), dir / "c"));
  const auto f = flat_stats(read_json(dir / "f" / "stats.json"));
  const auto c = flat_stats(read_json(dir / "c" / "stats.json"));
  for (const auto& [name, value] : f) {
    if (wall_clock(name)) continue;
    ASSERT_TRUE(c.count(name)) << name;
    EXPECT_EQ(c.at(name), value) << name;
  }
  expect_same_image(io::read_exr(dir / "f" / "image.exr"), io::read_exr(dir / "c" / "image.exr"));
  for (const char* name :
       {"cycles.total", "frame_time_ms", "cycles.bottleneck", "sim.events", "sim.cycles_per_second",
        "units.shader_array.busy", "units.rop.utilization", "units.mapper.starved",
        "units.rasterizer.blocked", "timing.hits_on_pending"})
    EXPECT_TRUE(c.count(name)) << name;
  EXPECT_TRUE(c.count("fifos.mapper_shader.occupancy.mean") ||
              c.count("fifos.mapper_shader.occupancy.buckets"));
  EXPECT_FALSE(f.count("cycles.total"));  // no timed model in functional mode
  EXPECT_TRUE(f.count("cycles.estimate"));
  EXPECT_EQ(c.at("cycles.estimate"), f.at("cycles.estimate"));
  EXPECT_GE(c.at("cycles.total").get<double>(), c.at("cycles.estimate").get<double>());
  EXPECT_EQ(c.at("timing.rop_samples"), c.at("shading.lookups"));
  EXPECT_NEAR(c.at("frame_time_ms").get<double>(), c.at("cycles.total").get<double>() / 1e6, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BundledScene, ::testing::Values("courtyard", "subd", "arena"),
                         [](const auto& p) { return p.param; });

nlohmann::json without_wall_clock(nlohmann::json j) {
  j.erase("provenance");
  auto& sim = j.at("stats").at("sim");
  for (const char* k :
       {"wall_seconds", "peak_rss_bytes", "samples_per_second", "cycles_per_second"})
    sim.erase(k);
  return j;
}

TEST(TimedRun, DeterministicToTheByte) {
  TempDir dir;
  auto sets = small("arena", "cycle");
  sets.push_back("timing.timeline=true");
  sets.push_back("timing.timeline_end=20000");
  ASSERT_TRUE(run_command("configs/base.yaml", sets, dir / "a"));
  ASSERT_TRUE(run_command("configs/base.yaml", sets, dir / "b"));
  EXPECT_EQ(without_wall_clock(read_json(dir / "a" / "stats.json")).dump(),
            without_wall_clock(read_json(dir / "b" / "stats.json")).dump());
  EXPECT_EQ(read_text(dir / "a" / "timeline.json"), read_text(dir / "b" / "timeline.json"));
  EXPECT_TRUE(read_json(dir / "a" / "timeline.json").at("traceEvents").is_array());
}

TEST(TimedRun, ExampleConfigLoads) {
  const auto c = config::load_run_config(source_path("configs/timing_cycle.yaml"));
  EXPECT_EQ(c.timing.mode, config::TimingMode::cycle);
  EXPECT_TRUE(c.timing.timeline);
}

}  // namespace
}  // namespace blursim::test
