// One frame's per-sample state: the visibility samples of every pixel, their skip bins, the
// depth buffer and the sample colours, plus the per-pixel heat and sample-count maps. The
// raster loop fills them, the resolve reads them.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "models/geometry/triangle5d.hpp"
#include "models/raster/sample_pattern.hpp"
#include "sim/kernel/frame_buffer_allocator.hpp"
#include "sim/kernel/stats.hpp"

namespace blursim::pipeline {

// frame.*: the frames and their sizes (MODEL.md §8).
struct FrameStats {
  explicit FrameStats(stats::Registry& r);
  stats::Counter& frames;
  stats::Counter& pixels;
  stats::Counter& spp;
  stats::Counter& samples;
  stats::Counter& effects_motion;
  stats::Counter& effects_defocus;
};

struct SampleBins {
  std::uint8_t t;   // TriangleBounds::time_bin
  std::uint8_t uv;  // lens_bin(u) + kLensBins · lens_bin(v)
};

// What a frame's sample pattern depends on: frames that agree on it share one pattern.
struct PatternKey {
  std::uint32_t width = 0, height = 0, spp = 0;
  raster::PatternSettings pattern;
  bool motion = false, defocus = false;  // the dimensions drawn
  bool operator==(const PatternKey&) const = default;
};

struct SampleBuffers {
  // Draws the pattern of every pixel (only the dimensions the key draws); depth, colours and maps
  // are left for for_frame to clear.
  explicit SampleBuffers(const PatternKey& key);
  // The buffers of a frame of `key`: these, cleared, when the pattern is the same (it is not
  // drawn again: frames of a sequence share it), else `slot` built anew. Counts the frame.
  static SampleBuffers& for_frame(std::optional<SampleBuffers>& slot, const PatternKey& key,
                                  const glm::vec4& background, FrameStats& stats);

  std::size_t index(std::uint32_t px, std::uint32_t py) const {
    return std::size_t{py} * width + px;
  }

  PatternKey key;
  std::uint32_t width, height, spp;
  kernel::FrameVector<raster::Sample5D> samples;  // pixel-major: (y·W + x)·spp + s
  // The skip test of every triangle and tile reads only the bins, so they are found once and
  // kept apart from the samples: a skipped sample then costs two bytes of memory traffic.
  kernel::FrameVector<SampleBins> bins;
  kernel::FrameVector<float> depth;
  kernel::FrameVector<glm::vec4> colour;
  std::vector<float> heat;    // per pixel: shader invocations attributed to the pixel that missed
  std::vector<float> counts;  // per pixel: covered samples
};

}  // namespace blursim::pipeline
