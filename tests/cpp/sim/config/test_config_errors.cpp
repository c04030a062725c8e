// Every error path of config loading: each names file:line:column, the key path, what was
// expected and what was found.
#include <gmock/gmock.h>

#include "tests/cpp/sim/config/config_fixture.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;

TEST_F(ConfigTest, MisspelledKeyNamesPositionPathAndSuggestion) {
  const std::string msg = error_of("scene: scene.yaml\ncache:\n  capacity_qauds: 64\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:3:3"));
  EXPECT_THAT(msg, HasSubstr("`cache.capacity_qauds`"));
  EXPECT_THAT(msg, HasSubstr("unknown key"));
  EXPECT_THAT(msg, HasSubstr("did you mean `cache.capacity_quads`?"));
}

TEST_F(ConfigTest, KeyUnderTheWrongGroupSuggestsTheRightOne) {
  const std::string msg = error_of("scene: scene.yaml\nshading:\n  capacity_quads: 64\n");
  EXPECT_THAT(msg, HasSubstr("did you mean `cache.capacity_quads`?"));
}

TEST_F(ConfigTest, UnknownTopLevelKey) {
  const std::string msg = error_of("scene: scene.yaml\nbanana: 3\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:2:1"));
  EXPECT_THAT(msg, HasSubstr("`banana`: unknown key"));
}

TEST_F(ConfigTest, WrongTypeSaysExpectedAndFound) {
  const std::string msg = error_of("scene: scene.yaml\ncache:\n  capacity_quads: lots\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:3:19"));
  EXPECT_THAT(msg, HasSubstr("`cache.capacity_quads`"));
  EXPECT_THAT(msg, HasSubstr("expected an integer in [1, 1048576] quads"));
  EXPECT_THAT(msg, HasSubstr("found `lots`"));
}

TEST_F(ConfigTest, QuotedNumberIsAStringNotAnInteger) {
  EXPECT_THAT(error_of("scene: scene.yaml\nseed: \"7\"\n"), HasSubstr("found the string \"7\""));
}

TEST_F(ConfigTest, FractionalIntegerIsRejected) {
  EXPECT_THAT(error_of("scene: scene.yaml\nframe: {spp: 2.5}\n"), HasSubstr("found `2.5`"));
}

TEST_F(ConfigTest, OutOfRangeValues) {
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: {capacity_quads: 0}\n"),
              HasSubstr("expected an integer in [1, 1048576] quads, found `0`"));
  EXPECT_THAT(error_of("scene: scene.yaml\nframe: {spp: 65}\n"), HasSubstr("[0, 64]"));
  EXPECT_THAT(error_of("scene: scene.yaml\nshading: {t_ref: 1.5}\n"),
              HasSubstr("expected a finite number in [0, 1] shutter, found `1.5`"));
  EXPECT_THAT(error_of("scene: scene.yaml\nseed: -1\n"), HasSubstr("`seed`"));
  // 1 is the instant the shutter closes, which no sample reaches.
  EXPECT_THAT(error_of("scene: scene.yaml\nshading: {t_ref: 1.0}\n"),
              ::testing::AllOf(HasSubstr("shading.t_ref"), HasSubstr("[0, 1)")));
}

TEST_F(ConfigTest, NonFiniteRealsAreRejected) {
  EXPECT_THAT(error_of("scene: scene.yaml\nshading: {t_ref: .nan}\n"), HasSubstr("finite"));
  EXPECT_THAT(error_of("scene: scene.yaml\nresolve: {radius: .inf}\n"), HasSubstr("finite"));
}

TEST_F(ConfigTest, UnknownChoiceListsTheAllowedOnesAndSuggests) {
  const std::string msg = error_of("scene: scene.yaml\ncache: {policy: lur}\n");
  EXPECT_THAT(msg, HasSubstr("`cache.policy`"));
  EXPECT_THAT(msg, HasSubstr("expected one of `lru`, `fifo`, `random`, `plru`"));
  EXPECT_THAT(msg, HasSubstr("did you mean `lru`?"));
}

TEST_F(ConfigTest, BooleansAreStrict) {
  EXPECT_THAT(error_of("scene: scene.yaml\noutput: {heatmap: 1}\n"),
              HasSubstr("expected true or false, found `1`"));
}

TEST_F(ConfigTest, GroupGivenAScalar) {
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: 64\n"),
              HasSubstr("expected a map of keys (`capacity_quads`"));
}

TEST_F(ConfigTest, KeyWithNoValue) {
  EXPECT_THAT(error_of("scene: scene.yaml\nseed:\n"), HasSubstr("`seed`: no value given"));
}

TEST_F(ConfigTest, MissingRequiredScene) {
  const std::string msg = error_of("seed: 3\n");
  EXPECT_THAT(msg, HasSubstr("`scene`: missing required key"));
  EXPECT_THAT(msg, HasSubstr("config.yaml"));
}

TEST_F(ConfigTest, SceneFileThatDoesNotExist) {
  const std::string msg = error_of("scene: nowhere.yaml\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:1:8"));
  EXPECT_THAT(msg, HasSubstr("file not found"));
  EXPECT_THAT(msg, HasSubstr("nowhere.yaml"));
}

TEST_F(ConfigTest, YamlSyntaxErrorHasLineAndColumn) {
  const std::string msg = error_of("scene: scene.yaml\ncache: {capacity_quads: 64\n");
  EXPECT_THAT(msg, HasSubstr("config.yaml:3:"));
  EXPECT_THAT(msg, HasSubstr("YAML syntax error"));
}

TEST_F(ConfigTest, EmptyAndCommentOnlyFiles) {
  EXPECT_THAT(error_of(""), HasSubstr("empty"));
  EXPECT_THAT(error_of("# nothing here\n"), HasSubstr("no keys"));
}

TEST_F(ConfigTest, TopLevelListIsRejected) {
  EXPECT_THAT(error_of("- a\n- b\n"), HasSubstr("expected a map of keys at the top level"));
}

TEST_F(ConfigTest, MissingFile) {
  try {
    config::load_run_config(dir_ / "absent.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
}

TEST_F(ConfigTest, CapacityMustBeAMultipleOfWays) {
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: {capacity_quads: 100, ways: 16}\n"),
              HasSubstr("key `cache.ways`: memo cache (capacity 100, ways 16): capacity must be "
                        "a multiple of ways"));
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: {capacity_quads: 4, ways: 8}\n"),
              HasSubstr("key `cache.ways`: memo cache (capacity 4, ways 8): ways must not exceed"));
}

TEST_F(ConfigTest, PseudoLruNeedsPowerOfTwoWays) {
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: {capacity_quads: 96, ways: 12, policy: plru}\n"),
              HasSubstr("key `cache.policy`: memo cache (capacity 96, ways 12): plru (tree "
                        "pseudo-LRU) needs a power-of-two number of ways, not 12"));
  // Fully associative: the capacity is the way count.
  EXPECT_THAT(error_of("scene: scene.yaml\ncache: {capacity_quads: 96, policy: plru}\n"),
              HasSubstr("key `cache.policy`: memo cache (capacity 96, ways 0): plru (tree "
                        "pseudo-LRU) needs a power-of-two number of ways, not 96"));
  EXPECT_EQ(
      load("scene: scene.yaml\ncache: {capacity_quads: 96, ways: 32, policy: plru}\n").cache.ways,
      32);
}

TEST_F(ConfigTest, RasterTilesMustLieInOneUnitsScreenTile) {
  EXPECT_THAT(error_of("scene: scene.yaml\nraster: {tile_size: 16}\n"
                       "cache: {raster_units: 4, unit_tile_px: 8}\n"),
              HasSubstr("cache.unit_tile_px (8) must be a multiple of raster.tile_size (16)"));
  EXPECT_THAT(error_of("scene: scene.yaml\nraster: {tile_size: 16}\n"
                       "cache: {raster_units: 2, unit_tile_px: 40}\n"),
              HasSubstr("(40) must be a multiple"));
  // One unit owns the whole screen: any tile size is fine.
  EXPECT_EQ(load("scene: scene.yaml\nraster: {tile_size: 16}\ncache: {unit_tile_px: 8}\n")
                .cache.unit_tile_px,
            8);
  EXPECT_EQ(load("scene: scene.yaml\nraster: {tile_size: 16}\n"
                 "cache: {raster_units: 4, unit_tile_px: 48}\n")
                .cache.unit_tile_px,
            48);
}

TEST_F(ConfigTest, TileSizeMustBeAPowerOfTwo) {
  EXPECT_THAT(error_of("scene: scene.yaml\nraster: {tile_size: 12}\n"),
              HasSubstr("power of two, found 12"));
}

}  // namespace
}  // namespace blursim::test
