// The timed model in process: timed and functional renders of the same frame give identical
// functional statistics and images (the timed model only observes the functional work), timed
// runs are deterministic, unit throughputs match their formulas, the bottleneck is found and
// moves cycles as it should, and the timeline is valid Chrome trace JSON inside its window.
#include <gtest/gtest.h>

#include <set>

#include "tests/cpp/support/command.hpp"
#include "timing_support.hpp"

namespace blursim::test {
namespace {

using pipeline::timed::Stage;

struct EqualityCase {
  const char* name;
  std::vector<std::string> sets;
};

class TimedEqualsFunctional : public ::testing::TestWithParam<EqualityCase> {};

TEST_P(TimedEqualsFunctional, SameStatisticsAndImage) {
  auto sets = GetParam().sets;
  sets.push_back("timing.mode=cycle");
  const auto c = make_config("", sets);
  const traces::Frame f = test_frame(64, 48, 4, 64, 4);
  FrameRun functional;
  render(c, f, functional);
  TimedFrameRun timed;
  render_timed(c, f, timed);
  expect_same_statistics(functional.registry, timed.registry);
  expect_same_statistics(timed.registry, functional.registry);
  expect_same_image(functional.images.image, timed.images.image);
  expect_same_image(functional.images.heatmap, timed.images.heatmap);
  EXPECT_GT(timed.model->cycles(), 0u);
  EXPECT_GE(static_cast<double>(timed.model->cycles()), timed.model->totals().estimate());
}

INSTANTIATE_TEST_SUITE_P(
    Configs, TimedEqualsFunctional,
    ::testing::Values(EqualityCase{"ds", {}},
                      EqualityCase{"tiny_cache", {"cache.capacity_quads=4", "cache.ways=2"}},
                      EqualityCase{"sort_last", {"cache.raster_units=4", "cache.unit_tile_px=16"}},
                      EqualityCase{"aas", {"shading.mode=aas"}},
                      EqualityCase{"supersample", {"shading.mode=supersample"}},
                      EqualityCase{
                          "few_pending",
                          {"timing.mapper.pending_limit=1", "timing.fifo.mapper_shader=1"}}),
    [](const auto& p) { return std::string(p.param.name); });

// Statistics of a timed run (functional and timed) as one registry.
void record_all(TimedFrameRun& run, stats::Registry& out_registry) {
  run.model->record_stats(out_registry, 0.0);
}

TEST(TimedModel, DeterministicAndMultiFrame) {
  const auto c =
      make_config("", {"timing.mode=cycle", "cache.raster_units=2", "cache.unit_tile_px=16"});
  const traces::Frame f = test_frame(48, 32, 4, 64, 3);
  TimedFrameRun a, b;
  render_timed(c, f, a, 2);
  render_timed(c, f, b, 2);
  stats::Registry ra, rb;
  record_all(a, ra);
  record_all(b, rb);
  expect_same_statistics(ra, rb);
  expect_same_statistics(a.registry, b.registry);
  EXPECT_TRUE(ra.contains("units.rasterizer_1.busy"));
  EXPECT_TRUE(ra.contains("fifos.mapper_shader_1.occupancy"));
  // Two frames take about twice as long as one.
  TimedFrameRun one;
  render_timed(c, f, one, 1);
  const double ratio =
      static_cast<double>(a.model->cycles()) / static_cast<double>(one.model->cycles());
  EXPECT_NEAR(ratio, 2.0, 0.1);
  // Every lookup's sample reaches the ROP.
  EXPECT_EQ(ra.get_counter("timing.rop_samples").value(), a.c("shading.lookups"));
}

TEST(TimedModel, HitsOnPendingWaitWithoutChangingTheCache) {
  // 4 spp, 1-px cells: the samples of a quad follow its miss closely, while it is being shaded.
  // A cache smaller than the frame's quads, so that it evicts too.
  const auto c = make_config("", {"timing.mode=cycle", "cache.capacity_quads=64"});
  const traces::Frame f = test_frame(32, 32, 4, 256);
  TimedFrameRun timed;
  render_timed(c, f, timed);
  EXPECT_GT(timed.model->hits_on_pending(), 0u);
  // The functional cache decides the outcomes: a hit on a quad in flight is a cache hit, and the
  // cache holds and evicts what it does without the timed model.
  FrameRun functional;
  render(c, f, functional);
  EXPECT_GT(functional.c("cache.evictions"), 0u);
  for (const char* name : {"cache.hits", "cache.misses", "cache.evictions"})
    EXPECT_EQ(timed.c(name), functional.c(name)) << name;
}

std::uint64_t cycles_of(const std::vector<std::string>& sets, const traces::Frame& f,
                        Stage* bottleneck = nullptr, FrameRun* stats_out = nullptr) {
  auto all = sets;
  all.push_back("timing.mode=cycle");
  const auto c = make_config("", all);
  TimedFrameRun run;
  render_timed(c, f, run);
  if (bottleneck) *bottleneck = run.model->bottleneck();
  if (stats_out) {
    stats_out->registry.counter("q", "", "").add(run.c("shading.quads_shaded"));
    stats_out->registry.counter("t", "", "").add(run.c("raster.sample_tests"));
    stats_out->registry.counter("tiles", "", "").add(run.c("raster.tiles"));
  }
  return run.model->cycles();
}

TEST(TimedModel, ShaderBoundFrameTakesQuadsTimesCyclesPerQuadOverCores) {
  const traces::Frame f = test_frame(64, 64, 1, 1024);
  Stage b{};
  FrameRun counts;
  const std::vector<std::string> sets = {"timing.shader.cores=12", "timing.shader.simd_lanes=32"};
  const double cycles = static_cast<double>(cycles_of(sets, f, &b, &counts));
  const double quads = static_cast<double>(counts.c("q"));
  const double expected = quads * std::ceil(4.0 * 1024 / 32) / 12;  // 128 cycles per quad
  EXPECT_EQ(b, Stage::shader_array);
  EXPECT_NEAR(cycles / expected, 1.0, 0.03) << cycles << " vs " << expected;
  // Half the cores: twice the cycles; the ROP at half rate: hardly any change.
  const double half =
      static_cast<double>(cycles_of({"timing.shader.cores=6", "timing.shader.simd_lanes=32"}, f));
  EXPECT_NEAR(half / cycles, 2.0, 0.1);
  const double rop = static_cast<double>(cycles_of(
      {"timing.shader.cores=12", "timing.shader.simd_lanes=32", "timing.rop.samples_per_cycle=8"},
      f));
  EXPECT_NEAR(rop / cycles, 1.0, 0.03);
}

TEST(TimedModel, RasterBoundFrameTakesSampleTestsOverRate) {
  const traces::Frame f = test_frame(64, 64, 4, 16);
  Stage b{};
  FrameRun counts;
  const double cycles = static_cast<double>(
      cycles_of({"timing.rasterizer.sample_tests_per_cycle=2"}, f, &b, &counts));
  const double expected = static_cast<double>(counts.c("t")) / 2;
  EXPECT_EQ(b, Stage::rasterizer);
  EXPECT_NEAR(cycles / expected, 1.0, 0.03) << cycles << " vs " << expected;
  const double half =
      static_cast<double>(cycles_of({"timing.rasterizer.sample_tests_per_cycle=1"}, f));
  EXPECT_NEAR(half / cycles, 2.0, 0.1);
  const double other = static_cast<double>(cycles_of(
      {"timing.rasterizer.sample_tests_per_cycle=2", "timing.mapper.lookups_per_cycle=4"}, f));
  EXPECT_NEAR(other / cycles, 1.0, 0.03);
}

// A mapper must get exactly its own tiles' lookups; work that breaks this (a raster tile spanning
// two units' screen tiles, which the config check forbids) is an internal error, not a crash.
TEST(TimedModel, LookupsOfAnotherUnitsTileAreAnInternalError) {
  const auto c =
      make_config("", {"timing.mode=cycle", "cache.raster_units=2", "cache.unit_tile_px=16"});
  auto fed = [&](std::uint32_t lookup_unit, std::uint32_t tile_unit, std::uint32_t passed) {
    pipeline::timed::TimedPipeline model{pipeline::timed::TimingParams(c)};
    model.triangle(pipeline::TriangleWork{0, 0, false, 0, 1});
    model.lookup(pipeline::LookupWork{lookup_unit, cache::QuadKey{}, cache::Outcome::miss, 64, 4});
    model.tile(pipeline::TileWork{tile_unit, 0, 0, 8, 8, 4, 1, passed});
    model.frame_done();
    return model.cycles();
  };
  EXPECT_GT(fed(1, 1, 1), 0u);
  EXPECT_THROW(fed(1, 0, 1), InternalError);
  EXPECT_THROW(fed(0, 0, 2), InternalError);  // a lookup missing
}

TEST(TimedModel, EstimateIsTheBusiestUnitsWork) {
  const traces::Frame f = test_frame(64, 64, 4, 16);
  const auto c =
      make_config("", {"timing.mode=cycle", "timing.rasterizer.sample_tests_per_cycle=1"});
  TimedFrameRun run;
  render_timed(c, f, run);
  EXPECT_EQ(run.model->totals().bottleneck(), Stage::rasterizer);
  EXPECT_NEAR(static_cast<double>(run.model->cycles()) / run.model->totals().estimate(), 1.0, 0.03);
}

TEST(Timeline, ValidTraceEventsInsideTheWindow) {
  TempDir dir;
  const auto c = make_config("", {"timing.mode=cycle", "timing.timeline=true",
                                  "timing.timeline_start=100", "timing.timeline_end=3000"});
  const traces::Frame f = test_frame(48, 32, 4, 64, 2);
  TimedFrameRun run;
  render_timed(c, f, run);
  run.model->write_timeline(dir / "timeline.json");
  const auto j = read_json(dir / "timeline.json");
  ASSERT_TRUE(j.at("traceEvents").is_array());
  std::set<std::string> tracks, counters;
  std::size_t busy = 0;
  for (const auto& e : j.at("traceEvents")) {
    const std::string ph = e.at("ph");
    if (ph == "M" && e.at("name") == "thread_name")
      tracks.insert(e.at("args").at("name").get<std::string>());
    if (ph == "X") {
      ++busy;
      const double start = e.at("ts").get<double>() * 1000.0,
                   dur = e.at("dur").get<double>() * 1000.0;
      EXPECT_GE(start, 100.0 - 1e-6);
      EXPECT_LE(start + dur, 3000.0 + 1e-6);
      EXPECT_GT(dur, 0.0);
    }
    if (ph == "C") {
      counters.insert(e.at("name").get<std::string>());
      const double at = e.at("ts").get<double>() * 1000.0;
      EXPECT_GE(at, 100.0 - 1e-6);
      EXPECT_LT(at, 3000.0);
    }
  }
  for (const char* t :
       {"input_assembler", "setup", "rasterizer", "depth", "mapper", "shader_array", "rop"})
    EXPECT_EQ(tracks.count(t), 1u) << t;
  EXPECT_GT(busy, 0u);
  EXPECT_EQ(counters.count("fifos.mapper_shader"), 1u);
  EXPECT_EQ(counters.count("cache mapper hit rate"), 1u);
  EXPECT_FALSE(j.at("otherData").at("truncated").get<bool>());

  // A narrower window holds fewer events.
  const auto narrow = make_config("", {"timing.mode=cycle", "timing.timeline=true",
                                       "timing.timeline_start=100", "timing.timeline_end=200"});
  TimedFrameRun small;
  render_timed(narrow, f, small);
  small.model->write_timeline(dir / "small.json");
  const auto k = read_json(dir / "small.json");
  EXPECT_LT(k.at("traceEvents").size(), j.at("traceEvents").size());
}

}  // namespace
}  // namespace blursim::test
