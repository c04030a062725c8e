// The real `blursim run` on the test scenes: effects auto vs forced give the same results on a
// static scene, motion-only scenes never take lens paths and defocus-only scenes never take time
// paths, two runs are identical, and the invariants of MODEL.md §8 hold.
#include <gtest/gtest.h>

#include <set>

#include "models/raster/sample_pattern.hpp"
#include "pipeline_support.hpp"
#include "sim/io/provenance.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

// Small viewports: the whole suite also runs under AddressSanitizer.
const std::vector<std::string> kSmall = {"frame.width=80", "frame.height=45"};

// stats.json keys that may differ between runs that must otherwise agree, and why:
//  provenance.*            the config hash names a different config; host, start time, wall time
//                          and peak RSS are properties of the run, not of the simulation;
//  sim.*                   wall time, RSS and samples per second: timing of the simulator;
//  raster.tests_by_path.*  which exact test each sample took: forcing an effect on moves every
//                          test to the time / lens / 5D path (that is what "on" means);
//  frame.effects.*         counts frames whose effect is simulated: "on" simulates it.
bool excluded_for_effects(const std::string& key) {
  return key.rfind("sim.", 0) == 0 || key.rfind("raster.tests_by_path.", 0) == 0 ||
         key.rfind("frame.effects.", 0) == 0;
}

std::vector<std::pair<std::string, nlohmann::json>> flat_stats(const nlohmann::json& j) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  flatten(j.at("stats"), "", out);
  return out;
}

TEST(RunEffects, AutoAndForcedEffectsAgreeOnAStaticScene) {
  TempDir dir;
  struct Variant {
    const char* name;
    std::vector<std::string> sets;
    const char* path;  // the test path every sample takes
  };
  const Variant variants[] = {{"auto", {}, "2d"},
                              {"motion_on", {"effects.motion=on"}, "time"},
                              {"defocus_on", {"effects.defocus=on"}, "lens"},
                              {"both_on", {"effects.motion=on", "effects.defocus=on"}, "5d"}};
  nlohmann::json first;
  std::string first_image;
  for (const auto& v : variants) {
    const auto out = dir / v.name;
    ASSERT_TRUE(run_command("configs/quick.yaml", with(kSmall, v.sets), out));
    const auto j = read_json(out / "stats.json");
    EXPECT_EQ(count(j, std::string("raster.tests_by_path.") + v.path),
              count(j, "raster.sample_tests"))
        << v.name;
    const std::string image = read_text(out / "image.exr");
    ASSERT_FALSE(image.empty());
    if (first.is_null()) {
      first = j;
      first_image = image;
      EXPECT_GT(count(j, "raster.samples_covered"), 1000u);
      continue;
    }
    EXPECT_TRUE(image == first_image) << v.name << ": image.exr differs from auto";
    const auto a = flat_stats(first), b = flat_stats(j);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].first, b[i].first);
      if (excluded_for_effects(a[i].first)) continue;
      EXPECT_EQ(a[i].second, b[i].second) << v.name << ": " << a[i].first;
    }
  }
}

TEST(RunEffects, MotionOnlySceneNeverTakesALensPath) {
  TempDir dir;
  ASSERT_TRUE(
      run_command("configs/quick.yaml", with(kSmall, {test_scene_set("motion_only")}), dir.path()));
  const auto j = read_json(dir / "stats.json");
  EXPECT_EQ(count(j, "frame.effects.motion"), 1u);
  EXPECT_EQ(count(j, "frame.effects.defocus"), 0u);
  EXPECT_EQ(count(j, "raster.tests_by_path.lens"), 0u);
  EXPECT_EQ(count(j, "raster.tests_by_path.5d"), 0u);
  EXPECT_GT(count(j, "raster.tests_by_path.time"), 0u);
  // Effects off: no time path either.
  TempDir off;
  ASSERT_TRUE(run_command("configs/quick.yaml",
                          with(kSmall, {test_scene_set("motion_only"), "effects.motion=off"}),
                          off.path()));
  const auto k = read_json(off / "stats.json");
  EXPECT_EQ(count(k, "raster.tests_by_path.2d"), count(k, "raster.sample_tests"));
}

TEST(RunEffects, DefocusOnlySceneNeverTakesATimePath) {
  TempDir dir;
  ASSERT_TRUE(run_command("configs/quick.yaml", with(kSmall, {test_scene_set("defocus_only")}),
                          dir.path()));
  const auto j = read_json(dir / "stats.json");
  EXPECT_EQ(count(j, "frame.effects.motion"), 0u);
  EXPECT_EQ(count(j, "frame.effects.defocus"), 1u);
  EXPECT_EQ(count(j, "raster.tests_by_path.time"), 0u);
  EXPECT_EQ(count(j, "raster.tests_by_path.5d"), 0u);
  EXPECT_GT(count(j, "raster.tests_by_path.lens"), 0u);
}

TEST(RunEffects, TheDriversSampleDimsDrawOnlyWhatTheFrameNeeds) {
  // The driver builds its pattern with dims {motion, defocus}: with dims {time} every sample has
  // (u, v) = (0, 0), with dims {lens} every t is t_ref.
  raster::PatternSettings ps;
  ps.spp = 16;
  ps.t_ref = 0.5f;
  const raster::SamplePattern p(ps);
  std::vector<raster::Sample5D> s(16);
  std::set<float> times, us;
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) {
      p.pixel_samples(x, y, {true, false}, s);
      for (const auto& e : s) {
        ASSERT_EQ(e.u, 0.0f);
        ASSERT_EQ(e.v, 0.0f);
        times.insert(e.t);
      }
      p.pixel_samples(x, y, {false, true}, s);
      for (const auto& e : s) {
        ASSERT_EQ(e.t, 0.5f);
        us.insert(e.u);
      }
    }
  EXPECT_GT(times.size(), 100u);
  EXPECT_GT(us.size(), 100u);
}

TEST(RunEffects, FrameWithMovingTrianglesAndAPinholeTakesOnlyTimePaths) {
  // Through render_frame directly: a moving triangle, lens radius 0.
  traces::Frame f = make_frame(48, 32, 4);
  f.effects.motion = true;
  f.camera.lens_radius = 0.0f;
  traces::Draw d;
  const glm::vec4 o[3] = {{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.5f, 0.5f, 1}};
  for (const auto& p : o) {
    d.indices.push_back(static_cast<std::uint32_t>(d.vertices.size()));
    d.vertices.push_back(vertex(p, p + glm::vec4(0.4f, 0, 0, 0)));
  }
  f.draws.push_back(d);
  FrameRun run;
  render(make_config(""), f, run);
  EXPECT_GT(run.c("raster.tests_by_path.time"), 0u);
  EXPECT_EQ(run.c("raster.tests_by_path.time"), run.c("raster.sample_tests"));
  EXPECT_EQ(run.c("frame.effects.defocus"), 0u);
}

bool volatile_key(const std::string& key) {
  return key.rfind("sim.", 0) == 0;
}

TEST(RunDeterminism, TwoRunsAreByteIdentical) {
  for (const char* scene : {"static_in_focus", "motion_only", "defocus_only"}) {
    TempDir a, b;
    const auto sets =
        with(kSmall, {test_scene_set(scene), "output.cache_trace=true", "output.heatmap=true"});
    ASSERT_TRUE(run_command("configs/quick.yaml", sets, a.path()));
    ASSERT_TRUE(run_command("configs/quick.yaml", sets, b.path()));
    EXPECT_TRUE(read_text(a / "image.exr") == read_text(b / "image.exr")) << scene;
    EXPECT_TRUE(read_text(a / "shading_heatmap.exr") == read_text(b / "shading_heatmap.exr"))
        << scene;
    EXPECT_TRUE(read_text(a / "cache_trace.csv") == read_text(b / "cache_trace.csv")) << scene;
    auto ja = read_json(a / "stats.json"), jb = read_json(b / "stats.json");
    // Provenance: only the fields documented as volatile may differ.
    for (const char* k : io::kVolatileProvenanceFields) {
      ja["provenance"].erase(k);
      jb["provenance"].erase(k);
    }
    EXPECT_EQ(ja["provenance"], jb["provenance"]) << scene;
    const auto fa = flat_stats(ja), fb = flat_stats(jb);
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t i = 0; i < fa.size(); ++i) {
      ASSERT_EQ(fa[i].first, fb[i].first);
      if (volatile_key(fa[i].first)) continue;
      EXPECT_EQ(fa[i].second, fb[i].second) << scene << ": " << fa[i].first;
    }
  }
}

void expect_invariants(const nlohmann::json& j, const std::string& what) {
  const auto lookups = count(j, "shading.lookups");
  EXPECT_EQ(count(j, "cache.hits") + count(j, "cache.misses"), lookups) << what;
  EXPECT_EQ(count(j, "shading.quads_shaded"), count(j, "cache.misses")) << what;
  EXPECT_LE(count(j, "shading.unique_quads"), count(j, "shading.quads_shaded")) << what;
  EXPECT_EQ(count(j, "shading.invocations"), 4 * count(j, "shading.quads_shaded")) << what;
  EXPECT_EQ(lookups, count(j, "depth.passed")) << what;
  EXPECT_EQ(count(j, "raster.samples_covered"), count(j, "depth.passed") + count(j, "depth.failed"))
      << what;
  EXPECT_EQ(count(j, "raster.sample_tests"),
            count(j, "raster.tests_by_path.2d") + count(j, "raster.tests_by_path.time") +
                count(j, "raster.tests_by_path.lens") + count(j, "raster.tests_by_path.5d"))
      << what;
  EXPECT_LE(count(j, "raster.samples_covered"), count(j, "raster.sample_tests")) << what;
  EXPECT_EQ(count(j, "frame.samples"), count(j, "frame.pixels") * count(j, "frame.spp")) << what;
}

TEST(RunInvariants, HoldOnEveryTestScene) {
  // (hard_cases: in test_run_cache.cpp, on smaller viewports.)
  for (const char* scene : {"static_in_focus", "motion_only", "defocus_only"})
    for (const char* cap : {"16", "1024"}) {
      TempDir dir;
      ASSERT_TRUE(run_command(
          "configs/quick.yaml",
          with(kSmall, {test_scene_set(scene), std::string("cache.capacity_quads=") + cap}),
          dir.path()));
      expect_invariants(read_json(dir / "stats.json"), std::string(scene) + " capacity " + cap);
    }
}

}  // namespace
}  // namespace blursim::test
