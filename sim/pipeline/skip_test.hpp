// The per-tile skip test of the raster loop (MODEL.md §3, per-tile intervals) on a run of
// consecutive samples: which of them have their time bin in the tile's time mask and their lens
// bins in its lens mask. The samples of a row of tile pixels are consecutive in the sample
// buffers, so the raster loop asks for a whole row at once; with AVX2 eight samples are tested
// per instruction. Both paths give the same bits (tests/cpp/sim/pipeline/test_skip_test.cpp).
#pragma once

#include <cstdint>

#include "sim/pipeline/sample_buffers.hpp"

namespace blursim::pipeline {

// Sets bit i of words (bit i % 64 of words[i / 64]) iff bit bins[i].t of tmask and bit
// bins[i].uv of uvmask are set, for i < n; clears the rest of the last word. `words` holds
// (n + 63) / 64 words.
void skip_test(const SampleBins* bins, std::size_t n, std::uint32_t tmask, std::uint64_t uvmask,
               std::uint64_t* words);
// The same, one sample at a time (the reference, and the path without AVX2).
void skip_test_scalar(const SampleBins* bins, std::size_t n, std::uint32_t tmask,
                      std::uint64_t uvmask, std::uint64_t* words);

// Bits [first, first + count) of `words` (count <= 64), as the low bits of the result.
inline std::uint64_t bit_range(const std::uint64_t* words, std::size_t first, unsigned count) {
  const std::size_t w = first / 64;
  const unsigned shift = static_cast<unsigned>(first % 64);
  std::uint64_t bits = words[w] >> shift;
  if (shift != 0 && shift + count > 64) bits |= words[w + 1] << (64 - shift);
  return count == 64 ? bits : bits & ((std::uint64_t{1} << count) - 1);
}

}  // namespace blursim::pipeline
