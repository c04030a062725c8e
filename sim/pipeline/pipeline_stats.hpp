// The functional statistics of MODEL.md §8. Each group is declared beside the unit that counts
// it (sample_buffers.hpp, raster_loop.hpp, shading_mapper.hpp); this aggregate registers them in
// the order stats.json lists them.
#pragma once

#include "sim/kernel/stats.hpp"
#include "sim/pipeline/blur_regime_stats.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"

namespace blursim::pipeline {

// image.*: set by the run against output.reference_image.
struct ImageStats {
  explicit ImageStats(stats::Registry& r);
  stats::Value& rmse;
  stats::Value& psnr;
};

struct PipelineStats {
  explicit PipelineStats(stats::Registry& r) : frame(r), blur(r), raster(r), shading(r), image(r) {}
  FrameStats frame;
  BlurRegimeStats blur;
  RasterStats raster;
  ShadingStats shading;
  ImageStats image;
};

}  // namespace blursim::pipeline
