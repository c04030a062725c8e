#include "sim/pipeline/variant_resolve.hpp"

#include <algorithm>

namespace blursim::pipeline {

VariantResolve::VariantResolve(const StreamedResolve& main)
    : own_(main),
      by_rows_(main.framebuffer().uses_box_fast_path()),
      own_rows_(main.framebuffer().height(), false) {}

void VariantResolve::add_rows(const SampleBuffers& b, const StreamedResolve& main,
                              std::span<const std::size_t> changed) {
  if (!by_rows_) {
    own_.add_rows(b);
    return;
  }
  // A sample of held row y goes to output row y or, rounded up, y + 1. A row becomes the
  // variant's own with what the main run's has added so far: the same samples, the same colours.
  const std::size_t row_samples = std::size_t{b.width} * b.spp;
  for (const std::size_t sample : changed) {
    const auto y = b.row0 + static_cast<std::uint32_t>(sample / row_samples);
    for (std::uint32_t row = y; row <= y + 1 && row < b.height; ++row)
      if (!own_rows_[row]) {
        own_rows_[row] = true;
        own_.copy_rows_from(main, row, row + 1);
      }
  }
  // The held rows' samples into its own rows that they reach, a run of rows at a time.
  const std::uint32_t out_end = std::min(b.height, b.row0 + b.rows + 1);
  for (std::uint32_t row = b.row0; row < out_end;) {
    if (!own_rows_[row]) {
      ++row;
      continue;
    }
    std::uint32_t end = row;
    while (end < out_end && own_rows_[end]) ++end;
    own_.add_rows_into(b, row, end);
    row = end;
  }
}

io::Image VariantResolve::image(const StreamedResolve& main) const {
  if (!by_rows_) return own_.image();
  const resolve::Framebuffer& mine = own_.framebuffer();
  const resolve::Framebuffer& theirs = main.framebuffer();
  io::Image image(mine.width(), mine.height());
  auto& r = image.add_channel("R");
  auto& g = image.add_channel("G");
  auto& bl = image.add_channel("B");
  for (std::uint32_t j = 0; j < mine.height(); ++j) {
    const resolve::Framebuffer& from = own_rows_[j] ? mine : theirs;
    for (std::uint32_t i = 0; i < mine.width(); ++i) {
      const glm::vec4 pixel = from.resolved_pixel(i, j);
      const std::size_t p = std::size_t{j} * mine.width() + i;
      r[p] = pixel.r;
      g[p] = pixel.g;
      bl[p] = pixel.b;
    }
  }
  return image;
}

}  // namespace blursim::pipeline
