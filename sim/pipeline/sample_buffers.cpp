#include "sim/pipeline/sample_buffers.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>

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

SampleBuffers::SampleBuffers(const PatternKey& k, std::uint32_t held_rows)
    : key(k), width(k.width), height(k.height), spp(k.spp), band_rows(held_rows) {
  if (spp > kMaxSpp) throw std::logic_error("SampleBuffers: more than 64 samples per pixel");
  const std::size_t n = std::size_t{width} * band_rows * spp;
  for (auto* values : {&sx, &sy, &u, &v, &t}) {
    values->resize(n + kGatherPad);
    std::fill(values->begin() + static_cast<std::ptrdiff_t>(n), values->end(), 0.0f);
  }
  bins.resize(n);
  depth.resize(n);
  colour.resize(n);
}

SampleBuffers& SampleBuffers::for_frame(std::optional<SampleBuffers>& slot, const PatternKey& key,
                                        std::uint32_t band_rows, FrameStats& stats) {
  if (!slot || slot->key != key || slot->band_rows != band_rows) {
    slot.reset();  // the old frame's memory first
    slot.emplace(key, band_rows);
  }
  SampleBuffers& b = *slot;
  b.heat.assign(std::size_t{b.width} * b.height, 0.0f);
  b.counts.assign(std::size_t{b.width} * b.height, 0.0f);
  stats.frames.add(1);
  if (stats.frames.value() == 1) stats.spp.add(b.spp);
  stats.pixels.add(std::uint64_t{b.width} * b.height);
  stats.samples.add(std::uint64_t{b.width} * b.height * b.spp);
  stats.effects_motion.add(key.motion ? 1 : 0);
  stats.effects_defocus.add(key.defocus ? 1 : 0);
  return b;
}

void SampleBuffers::hold_rows(std::uint32_t first_row, const glm::vec4& background) {
  const std::uint32_t n_rows = std::min(band_rows, height - first_row);
  const bool draw = row0 != first_row || rows != n_rows;  // new buffers hold no rows
  row0 = first_row;
  rows = n_rows;
  const std::optional<raster::SamplePattern> pattern =
      draw ? std::optional<raster::SamplePattern>(key.pattern) : std::nullopt;
  const raster::SampleDims dims{key.motion, key.defocus};
  const std::size_t row = std::size_t{width} * spp;
  // A pixel's samples are a function of the pixel alone, so rows are drawn on every thread
  // (kernel::set_threads), each writing only its own rows: the same buffers for any thread count.
  // The pages are first touched in parallel too.
  kernel::parallel_for(rows, [&](std::size_t y) {
    const auto py = static_cast<std::uint32_t>(row0 + y);
    if (draw) {
      std::array<raster::Sample5D, kMaxSpp> pixel;
      for (std::uint32_t x = 0; x < width; ++x) {
        const std::size_t first = first_sample(x, py);
        pattern->pixel_samples(x, py, dims, std::span<raster::Sample5D>(pixel.data(), spp));
        for (std::size_t s = 0; s < spp; ++s) {
          const raster::Sample5D& smp = pixel[s];
          const std::size_t i = first + s;
          sx[i] = smp.sx, sy[i] = smp.sy, u[i] = smp.u, v[i] = smp.v, t[i] = smp.t;
          bins[i] = {static_cast<std::uint8_t>(raster::TriangleBounds::time_bin(smp.t)),
                     static_cast<std::uint8_t>(raster::TriangleBounds::lens_bin(smp.u) +
                                               raster::kLensBins *
                                                   raster::TriangleBounds::lens_bin(smp.v))};
        }
      }
    }
    std::fill_n(depth.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                std::numeric_limits<float>::infinity());
    std::fill_n(colour.begin() + static_cast<std::ptrdiff_t>(y * row), row, background);
  });
}

}  // namespace blursim::pipeline
