#include "models/resolve/framebuffer.hpp"

#include <optional>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "models/common/errors.hpp"

namespace blursim::resolve {

Framebuffer::Framebuffer(std::uint32_t width, std::uint32_t height, const PixelFilterSpec& filter,
                         glm::vec4 background)
    : Framebuffer(width, height, make_pixel_filter(filter), background) {}

Framebuffer::Framebuffer(std::uint32_t width, std::uint32_t height,
                         std::unique_ptr<const PixelFilter> filter, glm::vec4 background)
    : width_(width), height_(height), filter_(std::move(filter)), background_(background) {
  if (width_ == 0 || height_ == 0) {
    throw InternalError("framebuffer size " + std::to_string(width_) + "x" +
                        std::to_string(height_) + " is empty; give both sides >= 1 px");
  }
  if (filter_ == nullptr) throw InternalError("framebuffer needs a pixel filter");
  unit_box_ = filter_->name() == "box" && filter_->radius() == 0.5f;
  pixels_.resize(std::size_t{width_} * height_);
}

void Framebuffer::accumulate(std::size_t pixel, double w, glm::vec4 rgba) {
  Accumulator& acc = pixels_[pixel];
  acc.r += w * rgba.r;
  acc.g += w * rgba.g;
  acc.b += w * rgba.b;
  acc.a += w * rgba.a;
  acc.w += w;
}

std::optional<std::size_t> Framebuffer::box_pixel(float x_px, float y_px) const {
  // Written so that NaN fails every comparison and is dropped.
  if (!(x_px >= 0.0f && x_px < static_cast<float>(width_) && y_px >= 0.0f &&
        y_px < static_cast<float>(height_)))
    return std::nullopt;
  const auto i = std::min(static_cast<std::size_t>(x_px), std::size_t{width_} - 1);
  const auto j = std::min(static_cast<std::size_t>(y_px), std::size_t{height_} - 1);
  return j * width_ + i;
}

void Framebuffer::add_sample(float x_px, float y_px, glm::vec4 rgba) {
  if (!unit_box_) {
    add_sample_filtered(x_px, y_px, rgba);
    return;
  }
  ++samples_added_;
  const std::optional<std::size_t> pixel = box_pixel(x_px, y_px);
  if (!pixel) {
    ++samples_dropped_;
    return;
  }
  accumulate(*pixel, 1.0, rgba);
}

void Framebuffer::add_box_sample_to_rows(float x_px, float y_px, glm::vec4 rgba,
                                         std::uint32_t row_begin, std::uint32_t row_end) {
  const std::optional<std::size_t> pixel = box_pixel(x_px, y_px);
  if (pixel && *pixel >= std::size_t{row_begin} * width_ && *pixel < std::size_t{row_end} * width_)
    accumulate(*pixel, 1.0, rgba);
}

void Framebuffer::add_sample_filtered(float x_px, float y_px, glm::vec4 rgba) {
  ++samples_added_;
  const double r = filter_->radius();
  const double x = x_px;
  const double y = y_px;
  // Pixel i is in reach iff |i + 0.5 − x| <= r; the filter decides the boundary itself.
  if (!(x + r >= 0.0 && x - r <= width_ && y + r >= 0.0 && y - r <= height_)) {
    ++samples_dropped_;
    return;
  }
  const auto first = [](double c, double radius) {
    return static_cast<std::int64_t>(std::max(0.0, std::ceil(c - radius - 0.5)));
  };
  const auto last = [](double c, double radius, std::uint32_t size) {
    return static_cast<std::int64_t>(
        std::min(static_cast<double>(size) - 1.0, std::floor(c + radius - 0.5)));
  };
  const std::int64_t i0 = first(x, r);
  const std::int64_t i1 = last(x, r, width_);
  const std::int64_t j0 = first(y, r);
  const std::int64_t j1 = last(y, r, height_);
  if (i1 < i0 || j1 < j0) {
    ++samples_dropped_;
    return;
  }
  weights_x_.resize(static_cast<std::size_t>(i1 - i0 + 1));
  weights_y_.resize(static_cast<std::size_t>(j1 - j0 + 1));
  for (std::int64_t i = i0; i <= i1; ++i) {
    const auto d = static_cast<float>(static_cast<double>(i) + 0.5 - x);
    weights_x_[static_cast<std::size_t>(i - i0)] = filter_->weight_1d(d);
  }
  for (std::int64_t j = j0; j <= j1; ++j) {
    const auto d = static_cast<float>(static_cast<double>(j) + 0.5 - y);
    weights_y_[static_cast<std::size_t>(j - j0)] = filter_->weight_1d(d);
  }
  for (std::int64_t j = j0; j <= j1; ++j) {
    const float wy = weights_y_[static_cast<std::size_t>(j - j0)];
    if (wy == 0.0f) continue;
    const std::size_t row = static_cast<std::size_t>(j) * width_;
    for (std::int64_t i = i0; i <= i1; ++i) {
      const float w = wy * weights_x_[static_cast<std::size_t>(i - i0)];
      if (w != 0.0f) accumulate(row + static_cast<std::size_t>(i), w, rgba);
    }
  }
}

glm::vec4 Framebuffer::resolved_pixel(std::uint32_t i, std::uint32_t j) const {
  const Accumulator& acc = pixels_.at(std::size_t{j} * width_ + i);
  if (!(acc.w != 0.0)) return background_;
  return {static_cast<float>(acc.r / acc.w), static_cast<float>(acc.g / acc.w),
          static_cast<float>(acc.b / acc.w), static_cast<float>(acc.a / acc.w)};
}

double Framebuffer::weight_sum(std::uint32_t i, std::uint32_t j) const {
  return pixels_.at(std::size_t{j} * width_ + i).w;
}

std::vector<glm::vec4> Framebuffer::resolve() const {
  std::vector<glm::vec4> out(pixels_.size());
  for (std::uint32_t j = 0; j < height_; ++j) {
    for (std::uint32_t i = 0; i < width_; ++i)
      out[std::size_t{j} * width_ + i] = resolved_pixel(i, j);
  }
  return out;
}

void Framebuffer::copy_rows_from(const Framebuffer& other, std::uint32_t row_begin,
                                 std::uint32_t row_end) {
  if (other.width_ != width_ || other.height_ != height_ || row_begin > row_end ||
      row_end > height_)
    throw InternalError("copy_rows_from: rows " + std::to_string(row_begin) + ".." +
                        std::to_string(row_end) + " of a " + std::to_string(other.width_) + "x" +
                        std::to_string(other.height_) + " framebuffer into a " +
                        std::to_string(width_) + "x" + std::to_string(height_) + " one");
  std::copy(other.pixels_.begin() + std::ptrdiff_t{row_begin} * width_,
            other.pixels_.begin() + std::ptrdiff_t{row_end} * width_,
            pixels_.begin() + std::ptrdiff_t{row_begin} * width_);
}

void Framebuffer::clear() {
  std::fill(pixels_.begin(), pixels_.end(), Accumulator{});
  samples_added_ = 0;
  samples_dropped_ = 0;
}

}  // namespace blursim::resolve
