// A float image with named planar channels ("R", "G", "B", optional "A", and extra channels such
// as a per-pixel shading count), and its OpenEXR reader and writer (32-bit float, ZIP).
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

namespace blursim::io {

class Image {
 public:
  Image() = default;
  Image(std::uint32_t width, std::uint32_t height) : width_(width), height_(height) {}

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::size_t pixel_count() const { return std::size_t{width_} * height_; }

  // Adds a channel filled with `fill`; returns its plane (row-major, top row first), which stays
  // valid as more channels are added.
  std::vector<float>& add_channel(const std::string& name, float fill = 0.0f);
  bool has_channel(const std::string& name) const;
  const std::vector<float>& channel(const std::string& name) const;  // throws if absent
  std::vector<float>& channel(const std::string& name);
  const std::vector<std::string>& channel_names() const { return names_; }

 private:
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::vector<std::string> names_;
  std::deque<std::vector<float>> planes_;  // a deque: add_channel never moves earlier planes
};

// How write_exr stores the pixels, both lossless: zip (OpenEXR's ZIP, blocks of 16 rows), or
// none. A rendered frame's floats hardly compress: at 640x360, ZIP takes 0.10-0.14 s to save a
// third of 2.8 MB, a sixth of a short run's time; a heat map shrinks to a tenth in 0.025 s.
enum class ExrCompression : std::uint8_t { zip, none };

// Writes every channel as 32-bit float. Throws InputError when the file cannot be written.
void write_exr(const std::filesystem::path& file, const Image& image,
               ExrCompression compression = ExrCompression::zip);

// Reads every channel as 32-bit float. A missing, truncated or corrupt file is an InputError
// (exit code 3) naming the file.
Image read_exr(const std::filesystem::path& file);

}  // namespace blursim::io
