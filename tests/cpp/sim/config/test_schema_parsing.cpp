#include "tests/cpp/sim/config/config_fixture.hpp"

namespace blursim::test {
namespace {

using config::EffectMode;

TEST_F(ConfigTest, DefaultsFillEveryKeyNotGiven) {
  const auto c = load("scene: scene.yaml\n");
  EXPECT_EQ(c.scene, (dir_ / "scene.yaml").lexically_normal());
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.cache.capacity_quads, 1024);
  EXPECT_EQ(c.cache.ways, 0);
  EXPECT_EQ(c.cache.policy, "lru");
  EXPECT_EQ(c.shading.mode, "ds");
  EXPECT_DOUBLE_EQ(c.shading.t_ref, 0.5);
  EXPECT_EQ(c.effects.motion, EffectMode::automatic);
  EXPECT_EQ(c.raster.tile_size, 8);
  EXPECT_TRUE(c.output.image);
  EXPECT_TRUE(c.output.reference_image.empty());
}

TEST_F(ConfigTest, GivenValuesOfEveryTypeAreParsed) {
  const auto c = load(
      "scene: scene.yaml\n"
      "seed: 42\n"
      "frame: {width: 320, height: 180, spp: 4}\n"
      "effects:\n  motion: on\n  defocus: off\n"
      "shading:\n  mode: supersample\n  t_ref: 0.25\n"
      "cache:\n  capacity_quads: 64\n  ways: 16\n  policy: plru\n"
      "raster:\n  backface_cull: true\n  tile_size: 16\n"
      "resolve: {filter: gaussian, radius: 1.5}\n");
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.frame.width, 320);
  EXPECT_EQ(c.frame.height, 180);
  EXPECT_EQ(c.frame.spp, 4);
  EXPECT_EQ(c.effects.motion, EffectMode::on);
  EXPECT_EQ(c.effects.defocus, EffectMode::off);
  EXPECT_EQ(c.shading.mode, "supersample");
  EXPECT_DOUBLE_EQ(c.shading.t_ref, 0.25);
  EXPECT_EQ(c.cache.capacity_quads, 64);
  EXPECT_EQ(c.cache.ways, 16);
  EXPECT_EQ(c.cache.policy, "plru");
  EXPECT_TRUE(c.raster.backface_cull);
  EXPECT_EQ(c.raster.tile_size, 16);
  EXPECT_EQ(c.resolve.filter, "gaussian");
  EXPECT_DOUBLE_EQ(c.resolve.radius, 1.5);
}

TEST_F(ConfigTest, IntegersAreAcceptedWhereRealsAreExpected) {
  EXPECT_DOUBLE_EQ(load("scene: scene.yaml\nresolve: {radius: 2}\n").resolve.radius, 2.0);
}

TEST_F(ConfigTest, EmptyGroupIsAllowed) {
  EXPECT_EQ(load("scene: scene.yaml\ncache:\n").cache.capacity_quads, 1024);
}

TEST_F(ConfigTest, ScenePathIsRelativeToTheConfigFile) {
  write("sub/scene2.yaml", "x: 1\n");
  write("sub/config.yaml", "scene: scene2.yaml\n");
  const auto c = config::load_run_config(dir_ / "sub/config.yaml");
  EXPECT_EQ(c.scene, (dir_ / "sub/scene2.yaml").lexically_normal());
}

TEST(RunSchema, EveryKeyIsDocumented) {
  for (const auto& k : config::run_schema().describe()) {
    EXPECT_FALSE(k.doc.empty()) << k.path;
    EXPECT_FALSE(k.default_text.empty()) << k.path;
    if (k.type == config::ValueType::choice) {
      EXPECT_GE(k.allowed.size(), 2u) << k.path;
    }
  }
}

TEST(RunSchema, KeyNamesUsedByStudiesExist) {
  for (const char* key : {"shading.mode", "cache.capacity_quads", "cache.ways", "cache.policy",
                          "frame.width", "frame.height", "frame.spp", "scene", "seed"})
    EXPECT_NE(config::run_schema().find(key), nullptr) << key;
}

}  // namespace
}  // namespace blursim::test
