#include <gmock/gmock.h>

#include "tests/cpp/sim/config/config_fixture.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;

TEST_F(ConfigTest, ResolvedConfigRoundTripsByteForByte) {
  const auto c = load(
      "scene: scene.yaml\nseed: 123456789\nshading: {t_ref: 0.1}\nresolve: {radius: 0.7}\n"
      "cache: {capacity_quads: 64, ways: 4, policy: random}\n");
  const std::string first = config::resolved_yaml(c);
  const auto again = config::load_run_config(write("resolved.yaml", first));
  const std::string second = config::resolved_yaml(again);
  EXPECT_EQ(first, second);
  EXPECT_EQ(config::config_hash(c), config::config_hash(again));
}

TEST_F(ConfigTest, ResolvedConfigListsEveryKey) {
  const std::string yaml = config::resolved_yaml(load("scene: scene.yaml\n"));
  for (const auto& k : config::run_schema().key_paths()) {
    const auto leaf = k.substr(k.rfind('.') + 1);
    EXPECT_THAT(yaml, HasSubstr(leaf + ":")) << k;
  }
  EXPECT_THAT(yaml, HasSubstr("capacity_quads: 1024"));
  EXPECT_THAT(yaml, HasSubstr("t_ref: 0.5"));
}

TEST_F(ConfigTest, RealsKeepFullPrecision) {
  const auto c = load("scene: scene.yaml\nshading: {t_ref: 0.30000000000000004}\n");
  const auto again = config::load_run_config(write("r.yaml", config::resolved_yaml(c)));
  EXPECT_EQ(c.shading.t_ref, again.shading.t_ref);
}

TEST_F(ConfigTest, HashDiffersWhenAValueDiffers) {
  const auto a = load("scene: scene.yaml\n");
  const auto b = load("scene: scene.yaml\n", {"cache.capacity_quads=64"});
  EXPECT_NE(config::config_hash(a), config::config_hash(b));
  EXPECT_EQ(config::config_hash(a).size(), 16u);
}

// host.* changes how the host runs a simulation, never its results: two configs that differ only
// there name the same run (one sweep folder), while the resolved config still records the value.
TEST_F(ConfigTest, HostKeysAreLeftOutOfTheHash) {
  const auto a = load("scene: scene.yaml\n");
  const auto b = load("scene: scene.yaml\nhost: {threads: 3}\n");
  EXPECT_EQ(b.host.threads, 3);
  EXPECT_EQ(config::config_hash(a), config::config_hash(b));
  EXPECT_THAT(config::resolved_yaml(b), HasSubstr("threads: 3"));
}

TEST_F(ConfigTest, JsonFormHasTheSameValues) {
  const auto c = load("scene: scene.yaml\ncache: {capacity_quads: 64}\n");
  const auto j = config::run_schema().to_json(c);
  EXPECT_EQ(j["cache"]["capacity_quads"], 64);
  EXPECT_EQ(j["cache"]["policy"], "lru");
  EXPECT_EQ(j["shading"]["t_ref"], 0.5);
}

}  // namespace
}  // namespace blursim::test
