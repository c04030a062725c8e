// Keys that have no effect where they are set, as the command reports them: one warning line on
// stderr from `run`, `config check` and `trace build`, exit 2 with --strict, and none for the
// bundled configs (sim/config/ineffective_keys.hpp; the scene's base_color in build_trace.cpp).
#include <gmock/gmock.h>

#include <nlohmann/json.hpp>

#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string assets() {
  return std::string(BLURSIM_SOURCE_DIR) + "/traces/assets";
}

class Strict : public ::testing::Test {
 protected:
  std::string file(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return "'" + (dir_ / name).string() + "'";
  }
  // A 32x18, 1-spp scene: one cube (a glTF with its own material) carrying `material`.
  std::string scene(const std::string& material) {
    return file("scene.yaml", "instances:\n  - {gltf: " + assets() +
                                  "/basic/cube/cube.gltf, material: " + material +
                                  "}\ncamera: {position: [0, 1, 4], target: [0, 0, 0], width: "
                                  "32, height: 18, spp: 1}\n");
  }
  std::string config(const std::string& extra = "") {
    return file("c.yaml", "scene: scene.yaml\n" + extra);
  }
  std::string out() const { return " --out '" + (dir_ / "out").string() + "'"; }
  TempDir dir_;
};

TEST_F(Strict, RunWarnsOnceNamingTheKeyAndStillRuns) {
  scene("{shader: lambert}");
  const auto r =
      run_blursim("run -q " + config("shading: {mode: supersample}\ncache: {ways: 4}\n") + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("c.yaml:3:15: `cache.ways` has no effect: shading.mode is "
                               "supersample"));
  EXPECT_THAT(r.err,
              HasSubstr("it counts with shading.mode ds, aas, aas_split, cps or texture_space"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "stats.json"));
}

TEST_F(Strict, StrictRunExitsTwoBeforeWritingAnything) {
  scene("{shader: lambert}");
  const auto r =
      run_blursim("run -q --strict " + config() + " --set timing.fifo.latency=3" + out());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--strict: 1 key has no effect"));
  EXPECT_THAT(r.err, HasSubstr("--set timing.fifo.latency=3: `timing.fifo.latency` has no effect"));
  EXPECT_THAT(r.err, HasSubstr("timing.mode: cycle"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  // The same key where it counts: no warning, and --strict runs.
  const auto ok = run_blursim("run -q --strict " + config() +
                              " --set timing.fifo.latency=3 --set timing.mode=cycle" + out());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.err, Not(HasSubstr("warning")));
}

TEST_F(Strict, ConfigCheckWarnsListsInJsonAndFailsWithStrict) {
  scene("{shader: lambert}");
  const std::string c = config("aas: {epsilon: 0.2}\n");
  const auto r = run_blursim("config check --json " + c);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("blursim: warning: "));
  EXPECT_THAT(
      r.err,
      HasSubstr("`aas.epsilon` has no effect: shading.mode is none of aas, aas_split, cps and "
                "texture_space"));
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0]["key"], "aas.epsilon");
  EXPECT_THAT(j["warnings"][0]["where"].get<std::string>(), HasSubstr("c.yaml:2:"));
  const auto strict = run_blursim("config check --strict " + c);
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_THAT(strict.err, HasSubstr("`aas.epsilon` has no effect"));
  EXPECT_TRUE(strict.out.empty());
  const auto counts = run_blursim("config check --strict --json " + c + " --set shading.mode=aas");
  EXPECT_EQ(counts.exit_code, 0) << counts.err;
  EXPECT_TRUE(nlohmann::json::parse(counts.out)["warnings"].empty());
}

TEST_F(Strict, AGltfBaseColorWithoutOverrideWarnsPointingAtOverrideGltf) {
  scene("{base_color: [1, 0, 0, 1]}");
  const auto r = run_blursim("run -q " + config() + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("scene.yaml:2:"));
  EXPECT_THAT(r.err, HasSubstr("`instances[0].material.base_color` has no effect: every "
                               "primitive of "));
  EXPECT_THAT(r.err, HasSubstr("add `override_gltf: true`"));
  const auto strict = run_blursim("run -q --strict " + config() + out());
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_THAT(strict.err, HasSubstr("override_gltf: true"));
  const auto built = run_blursim("trace build " + scene("{base_color: [1, 0, 0, 1]}") + " --out '" +
                                 (dir_ / "t.btrace").string() + "'");
  EXPECT_EQ(built.exit_code, 0) << built.err;
  EXPECT_THAT(built.err, HasSubstr("override_gltf: true"));
}

TEST_F(Strict, AGltfBaseColorCountsWithOverrideOrForPrimitivesWithoutAMaterial) {
  scene("{base_color: [1, 0, 0, 1], override_gltf: true}");
  auto r = run_blursim("run -q --strict " + config() + out());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("warning")));
  // sphere.gltf has no material: the base colour is its colour
  file("scene.yaml", "instances:\n  - {gltf: " + assets() +
                         "/basic/sphere/sphere.gltf, material: {base_color: [1, 0, 0, 1]}}\n"
                         "camera: {width: 32, height: 18, spp: 1}\n");
  r = run_blursim("run -q --strict " + config() + out());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // a material without base_color: shader and pattern apply to glTF materials too
  scene("{shader: pattern, pattern_frequency: 4}");
  r = run_blursim("run -q --strict " + config() + out());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(StrictBundled, DefaultsAndEveryBundledConfigGiveNoWarning) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(BLURSIM_SOURCE_DIR) / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    const auto folder = entry.path().parent_path().filename();
    if (folder == "sweeps" || folder == "studies") continue;  // tests/python checks their points
    const auto r = run_blursim("config check --strict '" + entry.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
    EXPECT_THAT(r.err, Not(HasSubstr("warning"))) << entry.path();
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(StrictBundled, BundledScenesGiveNoWarning) {
  namespace fs = std::filesystem;
  TempDir dir;
  for (const auto& entry : fs::directory_iterator(fs::path(BLURSIM_SOURCE_DIR) / "traces/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const auto r = run_blursim(
        "trace build '" + entry.path().string() + "' --set camera.width=32 " +
        "--set camera.height=18 --set camera.spp=1 --out '" + (dir / "t.btrace").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
    EXPECT_THAT(r.err, Not(HasSubstr("warning"))) << entry.path() << "\n" << r.err;
  }
}

}  // namespace
}  // namespace blursim::test
