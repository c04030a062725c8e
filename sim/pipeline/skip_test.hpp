// The per-tile skip test of the raster loop (MODEL.md §3, per-tile intervals and host culling) on
// a run of consecutive samples: which of them have their time bin and lens bins in the tile's
// masks (the modelled rasterizer's test) and also in their own pixel's (the simulator's finer
// one, which only drops samples that cannot be covered). The samples of a row of tile pixels are
// consecutive in the sample buffers, so the raster loop asks for a whole row at once; with AVX2
// eight samples are tested per instruction. Both paths give the same bits and counts
// (tests/cpp/sim/pipeline/test_skip_test.cpp).
#pragma once

#include <cstdint>

#include "models/raster/time_lens_bounds.hpp"
#include "sim/pipeline/sample_buffers.hpp"

namespace blursim::pipeline {

// A sample passes iff bit bins.t of `time` and bit bins.uv of `lens` are set.
struct SkipMasks {
  std::uint32_t time = ~0u;
  std::uint64_t lens = ~std::uint64_t{0};
};

// The host's masks of a run of pixels of one row: a sample of the run's pixel i with bins t and
// uv = u + kLensBins·v is kept iff bit u of columns[i][t] and bit v of (*row)[t] are set. With a
// mask per time bin, they keep apart the lens positions a blurred triangle reaches the pixel
// with at different times (raster::TimeLensBounds).
struct PixelMasks {
  const raster::LensByTime* columns;  // one per pixel of the run
  const raster::LensByTime* row;
};

// For the n samples of bins (pixel-major, spp per pixel): sets bit i of words (bit i % 64 of
// words[i / 64]) iff sample i passes `tile` and, when `pixels` is not null, its pixel's masks;
// clears the rest of the last word. Returns how many pass `tile` alone. `words` holds
// (n + 63) / 64 words.
std::uint32_t skip_test(const SampleBins* bins, std::size_t n, std::uint32_t spp, SkipMasks tile,
                        const PixelMasks* pixels, std::uint64_t* words);
// The same, one sample at a time (the reference, and the path without AVX2).
std::uint32_t skip_test_scalar(const SampleBins* bins, std::size_t n, std::uint32_t spp,
                               SkipMasks tile, const PixelMasks* pixels, std::uint64_t* words);

}  // namespace blursim::pipeline
