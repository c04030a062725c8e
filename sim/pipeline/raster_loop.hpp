// The raster side of the functional pipeline (MODEL.md §3): per triangle, culling, conservative
// bounds and the tiles in traversal order; per tile, the samples the per-tile time and lens
// intervals cannot rule out, tested together (the 5D coverage test), then handled one by one in
// the order of the walk, as the memoization cache must see them: the early depth test, and the
// shading mapper for each sample that passes.
#pragma once

#include <cstdint>
#include <vector>

#include "models/geometry/triangle5d.hpp"
#include "models/raster/coverage.hpp"
#include "models/raster/traversal.hpp"
#include "sim/config/run_config.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"
#include "sim/pipeline/work_observer.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// raster.* and depth.* (MODEL.md §8).
struct RasterStats {
  explicit RasterStats(stats::Registry& r);
  void finish();  // raster.ste

  stats::Counter& triangles;
  stats::Counter& culled_near;
  stats::Counter& culled_offscreen;
  stats::Counter& culled_degenerate;
  stats::Counter& tiles;
  stats::Counter& sample_tests;
  stats::Counter& samples_skipped;
  stats::Counter& samples_covered;
  stats::Counter& samples_backfacing;
  stats::Counter& tests_2d;
  stats::Counter& tests_time;
  stats::Counter& tests_lens;
  stats::Counter& tests_5d;
  stats::Value& ste;

  stats::Counter& depth_passed;
  stats::Counter& depth_failed;
};

class RasterLoop {
 public:
  RasterLoop(const config::RunConfig& config, const traces::Frame& frame,
             const geometry::EffectSwitches& effects, SampleBuffers& buffers, RasterStats& stats,
             ShadingMapper& mapper, WorkObserver* observer);

  // Rasterizes triangle `ti` of draw `di`, shading its visible samples through the mapper.
  void triangle(std::uint32_t di, std::uint32_t ti);

 private:
  std::uint32_t gather_tile(const raster::Tile& tile, std::uint32_t tmask, std::uint64_t uvmask);

  const config::RunConfig& c_;
  const traces::Frame& f_;
  SampleBuffers& buf_;
  RasterStats& st_;
  ShadingMapper& mapper_;
  WorkObserver* observer_;
  geometry::Viewport viewport_;
  geometry::EffectSwitches effects_;
  geometry::LensShear lens_;
  float t_ref_;
  raster::TileOrder order_;
  raster::SampleBatch batch_;  // a tile's samples to test
  struct BatchEntry {
    std::size_t sample;  // index in the sample buffers
    std::size_t pixel;
    std::uint32_t px, py;
  };
  std::vector<BatchEntry> batch_entries_;  // where batch_'s samples are
  std::vector<raster::Tile> tiles_;
};

}  // namespace blursim::pipeline
