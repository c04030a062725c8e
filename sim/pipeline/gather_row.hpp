// The samples of one row of a tile that passed the skip test (skip_test.hpp), appended to the
// batch of coverage tests in slot order (MODEL.md §3, order): the lens position and time as they
// are, the screen position in NDC (the pixel's corner plus the sample's offset, then
// geometry::px_to_ndc_x and px_to_ndc_y), and each one's place: `row_bits` | its slot. With AVX2
// eight slots a step, their values loaded as vectors and packed by a table of the step's pass
// bits; without, one sample at a time. Both give the same floats and places
// (tests/cpp/sim/pipeline/test_gather_row.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace blursim::pipeline {

// A tile row's samples: each array from the row's first sample, readable for 8 values past the
// row's last (SampleBuffers' kGatherPad).
struct RowSamples {
  const float *sx, *sy, *u, *v, *t;
  std::size_t slots;    // the row's pixels × spp
  std::uint32_t spp;    // at most 64
  std::uint32_t x0, y;  // the row's first pixel
  float width, height;  // the viewport, px
};

// Where the batch goes: from index m on, with room for 8 more values than are appended.
struct BatchColumns {
  float *x, *y, *u, *v, *t;
  std::uint32_t* place;
};

// Appends the row's slots whose bit is set in words (bit i % 64 of words[i / 64], none past the
// row) at index m on; returns the new m.
std::size_t gather_row(const RowSamples& row, const std::uint64_t* words, std::uint32_t row_bits,
                       const BatchColumns& out, std::size_t m);
// The same, one sample at a time (the reference, and the path without AVX2).
std::size_t gather_row_scalar(const RowSamples& row, const std::uint64_t* words,
                              std::uint32_t row_bits, const BatchColumns& out, std::size_t m);

}  // namespace blursim::pipeline
