// The resolve (MODEL.md §7), fed band by band: every sample's colour through the pixel filter,
// the held rows of the sample buffers at a time, so that a binned run (raster.bin_rows) never
// holds more than one band's samples. Bands are added top to bottom, each row's samples in
// order, so every pixel sums its samples in the same order whatever the band height: the image
// is the same bit for bit as one resolve of the whole frame.
#pragma once

#include <cstdint>

#include "models/resolve/framebuffer.hpp"
#include "sim/config/run_config.hpp"
#include "sim/io/image.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

class StreamedResolve {
 public:
  StreamedResolve(const config::RunConfig& config, const traces::Frame& frame, std::uint32_t width,
                  std::uint32_t height);

  // The buffers' held rows, after those above them.
  void add_rows(const SampleBuffers& buffers);
  // R, G, B (linear), once every row is added.
  io::Image image() const;

  // The pieces of a resolve that shares most rows with another (variant_resolve.hpp).
  const resolve::Framebuffer& framebuffer() const { return resolver_; }
  // With the 1-px box only: add_rows into the output rows [row_begin, row_end) alone, every
  // pixel of them getting its samples in add_rows' order.
  void add_rows_into(const SampleBuffers& buffers, std::uint32_t row_begin, std::uint32_t row_end);
  void copy_rows_from(const StreamedResolve& other, std::uint32_t row_begin,
                      std::uint32_t row_end) {
    resolver_.copy_rows_from(other.resolver_, row_begin, row_end);
  }

 private:
  resolve::Framebuffer resolver_;
};

}  // namespace blursim::pipeline
