#include <gmock/gmock.h>

#include "tests/cpp/sim/config/config_fixture.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;

TEST_F(ConfigTest, IncludedBaseIsOverriddenKeyByKey) {
  write("base.yaml", "scene: scene.yaml\ncache: {capacity_quads: 64, policy: fifo}\nseed: 5\n");
  const auto c = load("include: base.yaml\ncache: {capacity_quads: 128}\n");
  EXPECT_EQ(c.cache.capacity_quads, 128);  // overridden
  EXPECT_EQ(c.cache.policy, "fifo");       // kept from the base
  EXPECT_EQ(c.seed, 5u);
}

TEST_F(ConfigTest, IncludeListAppliesInOrderAndNests) {
  write("a.yaml", "scene: scene.yaml\nseed: 1\nframe: {spp: 4}\n");
  write("b.yaml", "include: a.yaml\nseed: 2\n");
  write("c.yaml", "seed: 3\nframe: {spp: 8}\n");
  const auto c = load("include: [b.yaml, c.yaml]\n");
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.frame.spp, 8);
}

TEST_F(ConfigTest, IncludePathsAreRelativeToTheIncludingFile) {
  write("bases/base.yaml", "include: deeper/root.yaml\nseed: 9\n");
  write("bases/deeper/root.yaml", "scene: ../../scene.yaml\n");
  const auto c = load("include: bases/base.yaml\n");
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.scene, (dir_ / "scene.yaml").lexically_normal());
}

TEST_F(ConfigTest, IncludeCycleIsAnError) {
  write("a.yaml", "include: b.yaml\n");
  write("b.yaml", "include: a.yaml\n");
  EXPECT_THAT(error_of("include: a.yaml\nscene: scene.yaml\n"), HasSubstr("include cycle"));
}

TEST_F(ConfigTest, SelfIncludeIsACycle) {
  EXPECT_THAT(error_of("include: config.yaml\nscene: scene.yaml\n"), HasSubstr("include cycle"));
}

TEST_F(ConfigTest, MissingIncludeNamesTheIncludingLine) {
  const std::string msg = error_of("scene: scene.yaml\ninclude: gone.yaml\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:2:10"));
  EXPECT_THAT(msg, HasSubstr("gone.yaml"));
}

TEST_F(ConfigTest, ErrorsInsideAnIncludedFileNameThatFile) {
  write("base.yaml", "scene: scene.yaml\ncache: {polcy: lru}\n");
  const std::string msg = error_of("include: base.yaml\n");
  EXPECT_THAT(msg, HasSubstr("base.yaml:2:9"));
  EXPECT_THAT(msg, HasSubstr("did you mean `cache.policy`?"));
}

TEST_F(ConfigTest, SetOverridesWithTheSameValidation) {
  const auto c = load("scene: scene.yaml\ncache: {capacity_quads: 64}\n",
                      {"cache.capacity_quads=4096", "shading.mode=supersample", "seed=11"});
  EXPECT_EQ(c.cache.capacity_quads, 4096);
  EXPECT_EQ(c.shading.mode, "supersample");
  EXPECT_EQ(c.seed, 11u);
}

TEST_F(ConfigTest, SetErrors) {
  EXPECT_THAT(
      error_of("scene: scene.yaml\n", {"cache.capacity_quads=0"}),
      HasSubstr("--set cache.capacity_quads=0: key `cache.capacity_quads`: expected an integer"));
  EXPECT_THAT(error_of("scene: scene.yaml\n", {"cache.capacty_quads=5"}),
              HasSubstr("did you mean `cache.capacity_quads`?"));
  EXPECT_THAT(error_of("scene: scene.yaml\n", {"cache=5"}), HasSubstr("is a group of keys"));
  EXPECT_THAT(error_of("scene: scene.yaml\n", {"novalue"}), HasSubstr("expected key.path=value"));
  EXPECT_THAT(error_of("scene: scene.yaml\n", {"seed="}), HasSubstr("no value given"));
}

TEST_F(ConfigTest, SetCanSupplyTheRequiredScene) {
  const auto scene = (dir_ / "scene.yaml").string();
  EXPECT_EQ(load("seed: 2\n", {"scene=" + scene}).scene, scene);
}

}  // namespace
}  // namespace blursim::test
