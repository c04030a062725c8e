#include "sim/pipeline/sample_buffers.hpp"

#include <algorithm>
#include <limits>
#include <span>

#include "models/raster/bounds.hpp"
#include "sim/kernel/threads.hpp"

namespace blursim::pipeline {

FrameStats::FrameStats(stats::Registry& r)
    : frames(r.counter("frame.count", "frames", "frames rendered")),
      pixels(r.counter("frame.pixels", "px", "W·H, summed over frames")),
      spp(r.counter("frame.spp", "samples", "visibility samples per pixel")),
      samples(r.counter("frame.samples", "samples", "W·H·spp, summed over frames")),
      effects_motion(r.counter("frame.effects.motion", "frames",
                               "frames in which motion blur is simulated (time is sampled)")),
      effects_defocus(
          r.counter("frame.effects.defocus", "frames",
                    "frames in which defocus blur is simulated (the lens is sampled)")) {}

SampleBuffers::SampleBuffers(const PatternKey& k)
    : key(k), width(k.width), height(k.height), spp(k.spp) {
  const std::size_t n = std::size_t{width} * height * spp;
  samples.resize(n);
  const raster::SamplePattern pattern(k.pattern);
  const raster::SampleDims dims{k.motion, k.defocus};
  bins.resize(n);
  // A pixel's samples are a function of the pixel alone, so rows are drawn on every thread
  // (kernel::set_threads), each writing only its own rows: the same buffers for any thread count.
  const std::uint32_t w = width, n_spp = spp;
  kernel::parallel_for(height, [&](std::size_t y) {
    const auto py = static_cast<std::uint32_t>(y);
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t first = index(x, py) * n_spp;
      pattern.pixel_samples(x, py, dims, std::span<raster::Sample5D>(&samples[first], n_spp));
      for (std::size_t i = first; i < first + n_spp; ++i)
        bins[i] = {static_cast<std::uint8_t>(raster::TriangleBounds::time_bin(samples[i].t)),
                   static_cast<std::uint8_t>(raster::TriangleBounds::lens_bin(samples[i].u) +
                                             raster::kLensBins *
                                                 raster::TriangleBounds::lens_bin(samples[i].v))};
    }
  });
}

SampleBuffers& SampleBuffers::for_frame(std::optional<SampleBuffers>& slot, const PatternKey& key,
                                        const glm::vec4& background, FrameStats& stats) {
  if (!slot || slot->key != key) {
    slot.reset();  // the old frame's memory first
    slot.emplace(key);
  }
  SampleBuffers& b = *slot;
  const std::size_t n = b.samples.size();
  // Filled on every thread, in blocks of rows: the pages are first touched in parallel too.
  b.depth.resize(n);
  b.colour.resize(n);
  const std::size_t row = std::size_t{b.width} * b.spp;
  kernel::parallel_for(b.height, [&](std::size_t y) {
    std::fill_n(b.depth.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                std::numeric_limits<float>::infinity());
    std::fill_n(b.colour.begin() + static_cast<std::ptrdiff_t>(y * row), row, background);
  });
  b.heat.assign(std::size_t{b.width} * b.height, 0.0f);
  b.counts.assign(std::size_t{b.width} * b.height, 0.0f);
  stats.frames.add(1);
  if (stats.frames.value() == 1) stats.spp.add(b.spp);
  stats.pixels.add(std::uint64_t{b.width} * b.height);
  stats.samples.add(n);
  stats.effects_motion.add(key.motion ? 1 : 0);
  stats.effects_defocus.add(key.defocus ? 1 : 0);
  return b;
}

}  // namespace blursim::pipeline
