// The accumulation framebuffer and resolve (MODEL.md §7). Each visibility sample at (x_px, y_px)
// (screen pixels, y down, pixel (i, j) centred at (i + 0.5, j + 0.5)) adds w·rgba and w to every
// pixel whose centre is within the filter radius, w = R(centre − sample); resolve() divides,
// pixel = Σw·c / Σw, and gives the background to pixels with Σw = 0. Linear RGBA.
//
// - Accumulators are double (Σw·c and Σw per pixel), and samples are summed in the order the
//   caller adds them, so a run is deterministic and its rounding negligible at any spp.
// - The 1-px box (box, radius 0.5) takes a fast path: the sample goes to pixel
//   (floor(x), floor(y)) with weight 1, the same as the general path gives (tested).
// - A sample with a non-finite position, or whose filter support misses the viewport, is
//   dropped and counted. Colours are summed as given (the shaders never produce NaN).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "models/resolve/pixel_filter.hpp"

namespace blursim::resolve {

class Framebuffer {
 public:
  // Throws InternalError for a zero size or a bad filter radius.
  Framebuffer(std::uint32_t width, std::uint32_t height, const PixelFilterSpec& filter,
              glm::vec4 background);
  Framebuffer(std::uint32_t width, std::uint32_t height, std::unique_ptr<const PixelFilter> filter,
              glm::vec4 background);

  // The fast path when the filter is the 1-px box, else add_sample_filtered.
  void add_sample(float x_px, float y_px, glm::vec4 rgba);
  // add_sample for the 1-px box (uses_box_fast_path), accumulating only if the sample's pixel is in
  // rows [row_begin, row_end), and counting nothing. A sample at y + sy can round up into the next
  // row, so a caller that offers source rows row_begin − 1 to row_end − 1 in order gives every
  // pixel of the band its samples in the order add_sample would: bands can then be resolved on
  // separate threads.
  void add_box_sample_to_rows(float x_px, float y_px, glm::vec4 rgba, std::uint32_t row_begin,
                              std::uint32_t row_end);
  // The general path for any filter (the reference for the fast path).
  void add_sample_filtered(float x_px, float y_px, glm::vec4 rgba);

  // Row-major, top row first, width·height pixels.
  std::vector<glm::vec4> resolve() const;
  glm::vec4 resolved_pixel(std::uint32_t i, std::uint32_t j) const;
  double weight_sum(std::uint32_t i, std::uint32_t j) const;

  // Zeroes the accumulators and the counters.
  void clear();
  // Rows [row_begin, row_end) of `other`'s accumulators in place of these (the same size).
  void copy_rows_from(const Framebuffer& other, std::uint32_t row_begin, std::uint32_t row_end);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  const PixelFilter& filter() const { return *filter_; }
  glm::vec4 background() const { return background_; }
  bool uses_box_fast_path() const { return unit_box_; }
  std::uint64_t samples_added() const { return samples_added_; }
  std::uint64_t samples_dropped() const { return samples_dropped_; }

 private:
  struct Accumulator {
    double r = 0.0, g = 0.0, b = 0.0, a = 0.0;
    double w = 0.0;
  };

  void accumulate(std::size_t pixel, double w, glm::vec4 rgba);
  // The 1-px box's pixel of a sample, or none when it falls outside the frame (or is NaN).
  std::optional<std::size_t> box_pixel(float x_px, float y_px) const;

  std::uint32_t width_;
  std::uint32_t height_;
  std::shared_ptr<const PixelFilter> filter_;  // immutable: copies of the framebuffer share it
  glm::vec4 background_;
  bool unit_box_;
  std::vector<Accumulator> pixels_;
  std::vector<float> weights_x_;  // scratch: the filter taps of one sample
  std::vector<float> weights_y_;
  std::uint64_t samples_added_ = 0;
  std::uint64_t samples_dropped_ = 0;
};

}  // namespace blursim::resolve
