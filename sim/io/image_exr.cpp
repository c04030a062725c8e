#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <utility>

#include "models/common/errors.hpp"
#include "sim/io/image.hpp"

namespace blursim::io {

std::vector<float>& Image::add_channel(const std::string& name, float fill) {
  if (has_channel(name)) throw InternalError("image channel '" + name + "' added twice");
  names_.push_back(name);
  return planes_.emplace_back(pixel_count(), fill);
}

bool Image::has_channel(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<float>& Image::channel(const std::string& name) const {
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw InternalError("image has no channel '" + name + "'");
  return planes_[static_cast<std::size_t>(it - names_.begin())];
}

std::vector<float>& Image::channel(const std::string& name) {
  return const_cast<std::vector<float>&>(std::as_const(*this).channel(name));
}

void write_exr(const std::filesystem::path& file, const Image& image) {
  if (image.width() == 0 || image.height() == 0)
    throw InternalError("cannot write an empty image to " + file.string());
  const int w = static_cast<int>(image.width());
  const int h = static_cast<int>(image.height());
  try {
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    for (const auto& name : image.channel_names()) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      // OpenEXR's slice API takes a mutable pointer even for writing.
      auto* base = reinterpret_cast<char*>(const_cast<float*>(image.channel(name).data()));
      frame.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                    sizeof(float) * static_cast<std::size_t>(w)));
    }
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
      Imf::OutputFile out(tmp.c_str(), header);
      out.setFrameBuffer(frame);
      out.writePixels(h);
    }
    std::filesystem::rename(tmp, file);
  } catch (const std::exception& e) {
    throw InputError("cannot write OpenEXR image " + file.string() + ": " + e.what());
  }
}

Image read_exr(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": image file not found");
  try {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    const long long w = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long h = static_cast<long long>(window.max.y) - window.min.y + 1;
    // Refuse absurd sizes from a corrupt header before allocating.
    if (w <= 0 || h <= 0 || w > 65536 || h > 65536)
      throw InputError(file.string() + ": OpenEXR data window of " + std::to_string(w) + "x" +
                       std::to_string(h) + " pixels is out of range (1 to 65536 per side)");
    Image image(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
    Imf::FrameBuffer frame;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
      auto& plane = image.add_channel(it.name());
      // Slices are addressed by absolute pixel coordinates: offset the base by the window origin.
      char* base =
          reinterpret_cast<char*>(plane.data()) - (static_cast<std::ptrdiff_t>(window.min.x) +
                                                   static_cast<std::ptrdiff_t>(window.min.y) * w) *
                                                      static_cast<std::ptrdiff_t>(sizeof(float));
      frame.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                         sizeof(float) * static_cast<std::size_t>(w)));
    }
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a readable OpenEXR image (" + e.what() +
                     "); re-create it or check that the file was fully written");
  }
}

}  // namespace blursim::io
