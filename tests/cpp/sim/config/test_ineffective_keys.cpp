// Keys given where they have no effect: one warning per rule of the table, none where the key
// counts or is not given, and --strict's error (sim/config/ineffective_keys.hpp).
#include <gmock/gmock.h>

#include <set>
#include <sstream>

#include "config_fixture.hpp"
#include "sim/config/ineffective_keys.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;

class IneffectiveKeys : public ConfigTest {
 protected:
  std::vector<config::KeyWarning> warnings(const std::string& text,
                                           const std::vector<std::string>& sets = {}) {
    config::FlatValues given;
    const auto c = config::load_run_config(write("config.yaml", text), sets, &given);
    return config::ineffective_keys(c, given);
  }
};

// A key given in a setting where it does nothing, what would make it count, and that setting.
struct Case {
  std::string key_value;  // "cache.ways=4"
  std::string idle;       // the --set that makes it idle ("" when the default does)
  std::string counts;     // the --set(s), space-separated, that make it count
  std::string fix;        // what the warning must say would make it count
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"cache.capacity_quads=64", "shading.mode=supersample", "shading.mode=ds",
       "shading.mode ds, aas, aas_split, cps or texture_space"},
      {"cache.ways=4", "shading.mode=supersample", "shading.mode=texture_space",
       "shading.mode ds, aas, aas_split, cps or texture_space"},
      {"cache.policy=fifo", "shading.mode=supersample", "shading.mode=cps",
       "shading.mode ds, aas, aas_split, cps or texture_space"},
      {"cache.across_frames=carry", "shading.mode=supersample", "shading.mode=aas",
       "shading.mode ds, aas, aas_split, cps or texture_space"},
      {"cache.unit_tile_px=32", "", "cache.raster_units=2", "cache.raster_units above 1"},
      {"aas.epsilon=0.2", "shading.mode=ds", "shading.mode=aas",
       "shading.mode aas, aas_split, cps or texture_space"},
      {"aas.max_spacing=4", "shading.mode=supersample", "shading.mode=aas_split",
       "shading.mode aas, aas_split, cps or texture_space"},
      {"aas.direction=mean", "shading.mode=ds", "shading.mode=cps",
       "shading.mode aas, aas_split, cps or texture_space"},
      {"aas.origin=screen", "shading.mode=supersample", "shading.mode=texture_space",
       "shading.mode aas, aas_split, cps or texture_space"},
      {"aas.split_px=16", "shading.mode=aas", "shading.mode=aas_split", "shading.mode: aas_split"},
      {"shading.ds_spacing=2", "shading.mode=aas", "shading.mode=ds", "shading.mode: ds"},
      {"sampling.shutter_taper=0.1", "sampling.shutter_shape=box",
       "sampling.shutter_shape=tapered_box", "sampling.shutter_shape: tapered_box"},
      {"sampling.aperture_taper=0.5", "", "sampling.aperture_shape=tapered_disk",
       "sampling.aperture_shape: tapered_disk"},
      {"effects.aperture_scale=2", "effects.defocus=off", "effects.defocus=on",
       "effects.defocus auto or on"},
      {"effects.shutter_scale=2", "effects.motion=off", "effects.motion=auto",
       "effects.motion auto or on"},
      {"timing.clock_mhz=500", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.mapper.hit_latency=8", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.mapper.pending_limit=8", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.shader.latency=8", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.shader.quads_in_flight=8", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.ia_setup=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.setup_raster=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.raster_depth=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.depth_mapper=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.mapper_shader=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.setup_shader=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.setup.aas_on=setup_alu", "shading.mode=ds", "shading.mode=aas",
       "shading.mode aas, aas_split, cps or texture_space"},
      {"timing.setup.alu_width=32", "shading.mode=aas",
       "shading.mode=aas timing.setup.aas_on=setup_alu", "timing.setup.aas_on: setup_alu"},
      {"timing.fifo.mapper_rop=4", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.fifo.latency=2", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.timeline=true", "", "timing.mode=cycle", "timing.mode: cycle"},
      {"timing.timeline_start=10", "timing.mode=cycle", "timing.mode=cycle timing.timeline=true",
       "timing.timeline: true"},
      {"timing.timeline_end=100", "timing.mode=cycle", "timing.mode=cycle timing.timeline=true",
       "timing.timeline: true"},
  };
  return all;
}

std::vector<std::string> sets_of(const std::string& a, const std::string& more) {
  std::vector<std::string> out{a};
  std::istringstream in(more);
  for (std::string s; in >> s;) out.push_back(s);
  return out;
}

TEST_F(IneffectiveKeys, EachRuleWarnsWhereItsKeyIsIdleAndNotWhereItCounts) {
  for (const auto& c : cases()) {
    const std::string key = c.key_value.substr(0, c.key_value.find('='));
    const auto idle = warnings("scene: scene.yaml\n", sets_of(c.key_value, c.idle));
    ASSERT_EQ(idle.size(), 1u) << c.key_value << " with " << c.idle;
    EXPECT_EQ(idle[0].key, key);
    EXPECT_THAT(idle[0].message, HasSubstr("`" + key + "` has no effect"));
    EXPECT_THAT(idle[0].message, HasSubstr(c.fix)) << c.key_value;
    // where: the --set argument that gave it
    EXPECT_EQ(idle[0].str().rfind("--set " + c.key_value + ": ", 0), 0u) << idle[0].str();
    EXPECT_TRUE(warnings("scene: scene.yaml\n", sets_of(c.key_value, c.counts)).empty())
        << c.key_value << " with " << c.counts;
  }
}

TEST_F(IneffectiveKeys, EveryRuleIsTestedAndNamesADeclaredKey) {
  std::set<std::string> tested;
  for (const auto& c : cases()) tested.insert(c.key_value.substr(0, c.key_value.find('=')));
  for (const auto& rule : config::ineffective_rules()) {
    EXPECT_NE(config::run_schema().find(std::string(rule.key)), nullptr) << rule.key;
    EXPECT_TRUE(tested.count(std::string(rule.key))) << rule.key << " has no test case";
    EXPECT_FALSE(rule.why.empty());
    EXPECT_THAT(std::string(rule.fix), HasSubstr("it counts with")) << rule.key;
  }
}

TEST_F(IneffectiveKeys, TheRatesThatFeedTheEstimateCountInFunctionalMode) {
  for (const char* key :
       {"timing.shader.cores=6", "timing.shader.simd_lanes=8", "timing.setup.cycles_per_triangle=2",
        "timing.rasterizer.sample_tests_per_cycle=16", "timing.rop.samples_per_cycle=8",
        "timing.mode=functional"})
    EXPECT_TRUE(warnings("scene: scene.yaml\n", {key}).empty()) << key;
}

TEST_F(IneffectiveKeys, KeysNotGivenAreNeverReported) {
  // Supersample mode with every cache and AAS key at its default: nothing was given to warn of.
  EXPECT_TRUE(warnings("scene: scene.yaml\nshading: {mode: supersample}\n").empty());
  EXPECT_TRUE(warnings("scene: scene.yaml\n").empty());
}

TEST_F(IneffectiveKeys, AKeyInTheFileIsReportedAtItsLineAndAnIncludedOneToo) {
  write("base.yaml", "scene: scene.yaml\naas:\n  epsilon: 0.2\n");
  const auto w = warnings("include: base.yaml\ncache:\n  ways: 4\nshading: {mode: supersample}\n");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].key, "aas.epsilon");
  EXPECT_THAT(w[0].str(), HasSubstr("base.yaml:3:12: `aas.epsilon` has no effect"));
  EXPECT_EQ(w[1].key, "cache.ways");
  EXPECT_THAT(w[1].str(), HasSubstr("config.yaml:3:9: `cache.ways` has no effect"));
}

TEST_F(IneffectiveKeys, AKeyIdleForTwoReasonsIsReportedOnce) {
  const auto w = warnings("scene: scene.yaml\ntiming: {timeline_start: 5}\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_THAT(w[0].message, HasSubstr("timing.mode: cycle"));
}

TEST_F(IneffectiveKeys, WarningsAreOneLineEachAndStrictMakesThemAnErrorOfExitTwo) {
  const auto w = warnings("scene: scene.yaml\n", {"cache.ways=2", "shading.mode=supersample"});
  std::ostringstream err;
  config::report_warnings(w, false, err);
  EXPECT_EQ(err.str(), "blursim: warning: " + w[0].str() + "\n");
  try {
    config::report_warnings(w, true, err);
    ADD_FAILURE() << "--strict did not throw";
  } catch (const UserError& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    EXPECT_THAT(e.what(), HasSubstr("--strict: 1 key has no effect"));
    EXPECT_THAT(e.what(), HasSubstr(w[0].str()));
  }
  std::ostringstream quiet;
  config::report_warnings({}, true, quiet);  // nothing to report: no error
  EXPECT_EQ(quiet.str(), "");
}

}  // namespace
}  // namespace blursim::test
