// A frame's per-sample state for the rows it holds (all of them, or one bin of raster.bin_rows):
// their visibility samples, skip bins, depth buffer and sample colours; plus the frame's
// per-pixel heat and sample-count maps. The raster loop fills them, the resolve reads them.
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

// The most samples a pixel has (frame.spp's limit), and the zeros past each sample array's end.
inline constexpr std::uint32_t kMaxSpp = 64;
inline constexpr std::size_t kGatherPad = 8;

struct SampleBins {
  std::uint8_t t;   // TriangleBounds::time_bin
  std::uint8_t uv;  // lens_bin(u) + kLensBins · lens_bin(v)
};

// The bins of n samples from their times and lens positions: TriangleBounds::time_bin(t[i]) and
// lens_bin(u[i]) + kLensBins · lens_bin(v[i]). With AVX2 eight at a time, the same values.
void bins_of(const float* t, const float* u, const float* v, std::size_t n, SampleBins* out);
void bins_of_scalar(const float* t, const float* u, const float* v, std::size_t n, SampleBins* out);

// What a frame's sample pattern depends on: frames that agree on it share one pattern.
struct PatternKey {
  std::uint32_t width = 0, height = 0, spp = 0;
  raster::PatternSettings pattern;
  bool motion = false, defocus = false;  // the dimensions drawn
  bool operator==(const PatternKey&) const = default;
};

// The samples of one band of full-width pixel rows (the whole frame in immediate mode, one bin of
// raster.bin_rows in binned rendering): their pattern, skip bins, depth and colours; and the
// per-pixel maps of the whole frame.
struct SampleBuffers {
  // Room for `band_rows` rows of `key`'s frame; hold_rows draws them.
  SampleBuffers(const PatternKey& key, std::uint32_t band_rows);
  // The buffers of a frame of `key` held `band_rows` rows at a time: these when their key and
  // band are the same (their pattern is kept: frames of a sequence share it), else `slot` built
  // anew. Clears the maps and counts the frame.
  static SampleBuffers& for_frame(std::optional<SampleBuffers>& slot, const PatternKey& key,
                                  std::uint32_t band_rows, FrameStats& stats);
  // Holds rows [first_row, first_row + band_rows) (fewer at the bottom): draws their pattern
  // unless it is held already, and clears depth and colours.
  void hold_rows(std::uint32_t first_row, const glm::vec4& background);

  // Of the frame's pixel (px, py): its index in the per-pixel maps; the index of its first
  // sample in the band's buffers (py must be a held row).
  std::size_t pixel_index(std::uint32_t px, std::uint32_t py) const {
    return std::size_t{py} * width + px;
  }
  std::size_t first_sample(std::uint32_t px, std::uint32_t py) const {
    return (std::size_t{py - row0} * width + px) * spp;
  }

  PatternKey key;
  std::uint32_t width, height, spp;
  std::uint32_t band_rows;  // rows held at most
  // The held rows, [row0, row0 + rows), whose pattern the samples and bins hold (none yet in
  // new buffers).
  std::uint32_t row0 = 0;
  std::uint32_t rows = 0;
  // The samples, pixel-major (((y − row0)·W + x)·spp + s), a value per array, so that a run of
  // consecutive samples' values loads as a vector (gather_row.hpp; each array has kGatherPad
  // zeros past its end for a vector that starts near it).
  kernel::FrameVector<float> sx, sy;  // position inside the pixel, [0, 1)
  kernel::FrameVector<float> u, v;    // lens position (Sample5D)
  kernel::FrameVector<float> t;       // time
  // The skip test of every triangle and tile reads only the bins, so they are found once and
  // kept apart from the samples: a skipped sample then costs two bytes of memory traffic.
  kernel::FrameVector<SampleBins> bins;
  kernel::FrameVector<float> depth;
  kernel::FrameVector<glm::vec4> colour;
  std::vector<float> heat;    // per pixel: shader invocations attributed to the pixel that missed
  std::vector<float> counts;  // per pixel: covered samples
};

}  // namespace blursim::pipeline
