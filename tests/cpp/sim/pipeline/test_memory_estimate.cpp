// The memory estimate counts what render_frame allocates, and a run over the limit is refused
// before it starts, naming the keys that drive it.
#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <cstdint>
#include <limits>

#include "models/common/errors.hpp"
#include "models/raster/sample_pattern.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/pipeline/memory_estimate.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::pipeline {
namespace {

using ::testing::HasSubstr;

traces::Trace one_frame(std::uint32_t w, std::uint32_t h, std::uint32_t spp) {
  traces::Trace t;
  t.frames.emplace_back();
  t.frames[0].width = w;
  t.frames[0].height = h;
  t.frames[0].spp = spp;
  return t;
}

TEST(MemoryEstimate, CountsTheSampleBuffersPerSampleAndTheImagesPerPixel) {
  const config::RunConfig c = config::default_run_config();  // frame.* = 0: the trace's size
  const MemoryEstimate small = estimate_memory(c, one_frame(100, 50, 4));
  const MemoryEstimate more_spp = estimate_memory(c, one_frame(100, 50, 8));
  EXPECT_EQ(small.bytes_per_sample,
            sizeof(raster::Sample5D) + sizeof(SampleBins) + sizeof(float) + sizeof(glm::vec4));
  // Four more samples per pixel add exactly their per-sample bytes, and the raster loop's hits
  // in flight (which grow with the samples up to a chunk's).
  const std::uint64_t four_spp = std::uint64_t{100} * 50 * 4;
  EXPECT_EQ(more_spp.bytes - small.bytes, four_spp * small.bytes_per_sample +
                                              RasterLoop::working_set_bytes(2 * four_spp) -
                                              RasterLoop::working_set_bytes(four_spp));
  EXPECT_EQ(RasterLoop::working_set_bytes(std::uint64_t{1} << 40),
            RasterLoop::working_set_bytes(std::uint64_t{1} << 30));  // bounded
  EXPECT_GT(small.bytes, four_spp * small.bytes_per_sample);         // plus the per-pixel part
  EXPECT_EQ(small.largest.width, 100u);
  EXPECT_EQ(small.largest.spp, 4u);
}

// Cache variants: each its heat map and caches; the fully associative LRU ones share stacks as
// deep as their largest capacity (60 bytes an entry per unit) and keep colours at every entry
// (64 bytes), so a small LRU variant beside a large one costs the large one's depth.
TEST(MemoryEstimate, CacheVariantsCountTheirCachesOrTheirShareOfTheStacks) {
  const traces::Trace trace = one_frame(100, 50, 4);
  const auto variant = [](int capacity, const char* policy, int units) {
    config::RunConfig c = config::default_run_config();
    c.cache.capacity_quads = capacity;
    c.cache.policy = policy;
    c.cache.raster_units = units;
    return c;
  };
  const config::RunConfig small = variant(16, "lru", 2), large = variant(4096, "lru", 2);
  const config::RunConfig fifo = variant(16, "fifo", 2);
  const config::RunConfig main = variant(1024, "lru", 2);
  const std::vector<const config::RunConfig*> none;
  EXPECT_EQ(variants_bytes(main, none, trace), 0u);
  // Per variant: its heat map and images per pixel, a bit per sample (here 100 x 50 x 4).
  const std::uint64_t heat = variants_bytes(main, std::vector{&fifo}, trace) - 2 * 16 * 112;
  EXPECT_EQ(heat, 100 * 50 * (2 * 4 + 5 * 8) + 100 * 50 * 4 / 8 + 1);
  EXPECT_EQ(variants_bytes(main, std::vector{&small}, trace), heat + 2 * 16 * (64 + 60));
  EXPECT_EQ(variants_bytes(main, std::vector{&small, &large}, trace),
            2 * heat + 2 * 4096 * (64 + 64 + 60));
  EXPECT_EQ(variants_bytes(main, std::vector{&small, &fifo, &large}, trace),
            3 * heat + 2 * 16 * 112 + 2 * 4096 * (64 + 64 + 60));
}

// Binned rendering holds one bin's samples: the per-sample part grows with the bin, not the frame.
TEST(MemoryEstimate, BinnedRenderingCountsTheSamplesOfOneBin) {
  config::RunConfig c = config::default_run_config();
  c.raster.bin_rows = 16;
  const MemoryEstimate small = estimate_memory(c, one_frame(100, 64, 4));
  const MemoryEstimate more_spp = estimate_memory(c, one_frame(100, 64, 8));
  const std::uint64_t bin_samples = std::uint64_t{100} * 16 * 4;
  EXPECT_EQ(small.held_samples, bin_samples);
  EXPECT_EQ(more_spp.bytes - small.bytes, bin_samples * small.bytes_per_sample +
                                              RasterLoop::working_set_bytes(2 * bin_samples) -
                                              RasterLoop::working_set_bytes(bin_samples));
  c.raster.bin_rows = 0;  // the whole frame at once
  EXPECT_EQ(estimate_memory(c, one_frame(100, 64, 4)).held_samples, 4 * bin_samples);
  c.raster.bin_rows = 128;  // a bin taller than the frame: the whole frame
  EXPECT_EQ(estimate_memory(c, one_frame(100, 64, 4)).held_samples, 4 * bin_samples);
  c.raster.bin_rows = 16;
  const MemoryEstimate big = estimate_memory(c, one_frame(16384, 16384, 64));
  try {
    refuse_if_too_big(big, big.bytes - 1, "test");
    FAIL() << "not refused";
  } catch (const UsageError& err) {
    EXPECT_THAT(err.what(), HasSubstr("16777216 of them held at once (raster.bin_rows)"));
  }
}

TEST(MemoryEstimate, TheConfigOverridesTheTracesSizeAndTheLargestFrameCounts) {
  config::RunConfig c = config::default_run_config();
  traces::Trace t = one_frame(10, 10, 1);
  t.frames.push_back(t.frames[0]);
  t.frames[1].width = 40;
  EXPECT_EQ(estimate_memory(c, t).largest.width, 40u);
  c.frame.width = 640;
  c.frame.height = 360;
  c.frame.spp = 16;
  const MemoryEstimate e = estimate_memory(c, t);
  EXPECT_EQ(e.largest.width, 640u);
  EXPECT_EQ(e.largest.height, 360u);
  EXPECT_EQ(e.largest.spp, 16u);
}

TEST(MemoryEstimate, HugeFramesSaturateInsteadOfWrapping) {
  const MemoryEstimate e =
      estimate_memory(config::default_run_config(), one_frame(4'000'000'000u, 4'000'000'000u, 64));
  EXPECT_EQ(e.bytes, std::numeric_limits<std::uint64_t>::max());
}

TEST(MemoryEstimate, RefusalNamesTheKeysAndTheFix) {
  const MemoryEstimate e =
      estimate_memory(config::default_run_config(), one_frame(16384, 16384, 64));
  EXPECT_NO_THROW(refuse_if_too_big(e, e.bytes, "test"));
  try {
    refuse_if_too_big(e, e.bytes - 1, "--max-memory 1G");
    FAIL() << "not refused";
  } catch (const UsageError& err) {
    EXPECT_THAT(err.what(), HasSubstr("frame.width 16384 x frame.height 16384 x frame.spp 64"));
    EXPECT_THAT(err.what(), HasSubstr("--max-memory 1G"));
    EXPECT_THAT(err.what(), HasSubstr("lower frame.width, frame.height or frame.spp"));
    EXPECT_THAT(err.what(), HasSubstr("--set raster.bin_rows=32"));
  }
}

TEST(MemoryEstimate, SizesParseAndPrint) {
  EXPECT_EQ(parse_bytes("1000", "x"), 1000u);
  EXPECT_EQ(parse_bytes("64k", "x"), 64u << 10);
  EXPECT_EQ(parse_bytes("512M", "x"), 512u << 20);
  EXPECT_EQ(parse_bytes("8GiB", "x"), std::uint64_t{8} << 30);
  EXPECT_EQ(parse_bytes("2TB", "x"), std::uint64_t{2} << 40);
  for (const char* bad : {"", "G", "8x", "-1", "1.5G", "99999999999999999999", "16777216T"})
    EXPECT_THROW(parse_bytes(bad, "--max-memory"), UsageError) << bad;
  EXPECT_EQ(format_bytes(12), "12 bytes");
  EXPECT_EQ(format_bytes(1536), "1.50 KiB");
  EXPECT_EQ(format_bytes(std::uint64_t{693} << 30), "693.0 GiB");
}

// The run of the speed issue that ended in std::bad_alloc: refused before it starts (exit 2).
TEST(MemoryEstimate, TheCommandRefusesARunTooBigForTheMachine) {
  const test::TempDir dir;
  const std::string run = std::string("run ") + BLURSIM_SOURCE_DIR +
                          "/configs/quick.yaml -q --out '" + (dir / "out").string() + "' ";
  const auto r = test::run_blursim(run +
                                   "--set frame.width=16384 --set frame.height=16384 "
                                   "--set frame.spp=64");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("frame.width 16384 x frame.height 16384 x frame.spp 64"));
  const auto small = test::run_blursim(run + "--max-memory 1M");
  EXPECT_EQ(small.exit_code, 2) << small.err;
  EXPECT_THAT(small.err, HasSubstr("(--max-memory 1M)"));
}

}  // namespace
}  // namespace blursim::pipeline
