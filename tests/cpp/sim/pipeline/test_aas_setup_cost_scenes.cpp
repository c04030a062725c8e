// aas.setup_ops_per_triangle on the six benchmark scenes of the headline study, at its two sizes
// (issue: "about 100 ops per triangle", Vaidyanathan et al. 2012): the mean direction's setup
// (the default) counts at most 100 on each (the nearest direction's: test_aas_setup_cost.cpp).
// One sample per pixel: the setup runs per triangle, whatever the samples.
#include <gtest/gtest.h>

#include "pipeline_support.hpp"

namespace blursim::test {
namespace {

double setup_ops_per_triangle(const std::string& scene, int width, int height) {
  TempDir dir;
  const std::vector<std::string> sets = {
      scene_set("traces/scenes/" + scene + ".yaml"), "shading.mode=aas", "frame.spp=1",
      "frame.width=" + std::to_string(width), "frame.height=" + std::to_string(height)};
  EXPECT_TRUE(run_command("configs/base.yaml", sets, dir.path()));
  const auto j = read_json(dir / "stats.json");
  EXPECT_GT(count(j, "aas.primitives"), 0u);
  return stat(j, "aas.setup_ops_per_triangle").get<double>();
}

class BenchmarkScene : public ::testing::TestWithParam<const char*> {};

TEST_P(BenchmarkScene, AasSetupCountsAtMostAHundredOperationsPerTriangle) {
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1280, 720}}) {
    const double mean = setup_ops_per_triangle(GetParam(), w, h);
    std::printf("%s %dx%d: %.1f operations per triangle\n", GetParam(), w, h, mean);
    EXPECT_LE(mean, 100.0) << w << "x" << h;
  }
}

INSTANTIATE_TEST_SUITE_P(Headline, BenchmarkScene,
                         ::testing::Values("courtyard", "subd", "arena", "citadel", "subd11",
                                           "arena_blur"),
                         [](const auto& param_info) { return std::string(param_info.param); });

}  // namespace
}  // namespace blursim::test
