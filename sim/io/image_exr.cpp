#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>
#include <openexr.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "models/common/errors.hpp"
#include "sim/io/image.hpp"
#include "sim/kernel/threads.hpp"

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

void write_exr(const std::filesystem::path& file, const Image& image, ExrCompression compression) {
  if (image.width() == 0 || image.height() == 0)
    throw InternalError("cannot write an empty image to " + file.string());
  const int w = static_cast<int>(image.width());
  const int h = static_cast<int>(image.height());
  try {
    Imf::Header header(w, h);
    header.compression() =
        compression == ExrCompression::zip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION;
    Imf::FrameBuffer frame;
    for (const auto& name : image.channel_names()) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      // OpenEXR's slice API takes a mutable pointer even for writing.
      auto* base = reinterpret_cast<char*>(const_cast<float*>(image.channel(name).data()));
      frame.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                    sizeof(float) * static_cast<std::size_t>(w)));
    }
    const std::filesystem::path tmp = file.string() + ".tmp";
    // The line blocks are compressed on the run's host threads (OpenEXR's own pool, asleep
    // between images): each block alone, so the file is the same for any count.
    const int threads = kernel::threads() > 1 ? kernel::threads() : 0;
    if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
    {
      Imf::OutputFile out(tmp.c_str(), header, threads);
      out.setFrameBuffer(frame);
      out.writePixels(h);
    }
    std::filesystem::rename(tmp, file);
  } catch (const std::exception& e) {
    throw InputError("cannot write OpenEXR image " + file.string() + ": " + e.what());
  }
}

namespace {

// The limits a file must meet before OpenEXR (or we) allocate anything for it.
constexpr long long kMaxSide = 65536;
constexpr long long kMaxTileSide = 4096;
constexpr long long kMaxOrigin = 1 << 24;  // |data window corner|: keeps slice offsets in range
// The decoded planes (width × height × channels × 4 bytes) at most this many times the file:
// above zlib's best ratio (1032:1), so ZIP images (what blursim writes) of any content pass.
constexpr long long kMaxExpansion = 1100;

[[noreturn]] void corrupt(const std::filesystem::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what +
                   "; the file is corrupt or truncated (re-create it, or check that it was fully "
                   "written)");
}

// The value sizes of OpenEXR 3.1's attribute types that the C++ reader reads at a fixed size,
// whatever the header says; -1 for the others (read at the header's size, or parsed).
int fixed_attribute_size(const std::string& type) {
  static const std::pair<const char*, int> sizes[] = {
      {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
      {"compression", 1}, {"double", 8},   {"envmap", 1},
      {"float", 4},       {"int", 4},      {"keycode", 28},
      {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
      {"m44f", 64},       {"m44d", 128},   {"rational", 8},
      {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
      {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
      {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  for (const auto& [name, size] : sizes)
    if (type == name) return size;
  return -1;
}

// Checks the header with OpenEXR's C core before the C++ reader sees the file: the core checks
// every attribute against its type and the file's size, while the C++ reader (OpenEXR 3.1)
// allocates attribute values, previews and offset tables at the sizes the file claims, so a few
// damaged bytes could make it allocate gigabytes. Also refuses what blursim does not read
// (several parts, deep data) and data windows out of range. Returns the file's size.
std::uintmax_t check_exr_header(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read the image file (" + ec.message() + ")");
  std::string problem;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &problem;
  init.error_handler_fn = [](exr_const_context_t context, exr_result_t, const char* message) {
    void* user = nullptr;
    if (context != nullptr && exr_get_user_data(context, &user) == EXR_ERR_SUCCESS &&
        user != nullptr && static_cast<std::string*>(user)->empty())
      *static_cast<std::string*>(user) = message;
  };
  init.max_image_width = static_cast<int>(kMaxSide);
  init.max_image_height = static_cast<int>(kMaxSide);
  init.max_tile_width = static_cast<int>(kMaxTileSide);
  init.max_tile_height = static_cast<int>(kMaxTileSide);
  exr_context_t context = nullptr;
  const exr_result_t opened = exr_start_read(&context, file.c_str(), &init);
  int parts = 0;
  exr_storage_t storage = EXR_STORAGE_SCANLINE;
  exr_attr_box2i_t window{};
  const bool read = opened == EXR_ERR_SUCCESS && exr_get_count(context, &parts) == 0 &&
                    exr_get_storage(context, 0, &storage) == 0 &&
                    exr_get_data_window(context, 0, &window) == 0;
  exr_finish(&context);
  if (!read) {
    if (problem.empty()) problem = exr_get_default_error_message(opened);
    corrupt(file, "not a readable OpenEXR image (" + problem + ")");
  }
  if (parts != 1 || (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED))
    throw InputError(file.string() +
                     ": multi-part and deep OpenEXR images are not supported; save the image as "
                     "a single-part scanline or tiled image");
  // The core reads attributes of unknown types lazily and tolerates sizes the C++ reader ignores:
  // walk the header as the C++ reader will, and check that each attribute fits its type and the
  // file.
  std::ifstream in(file, std::ios::binary);
  in.seekg(8);  // after the magic number and the version
  auto read_name = [&] {
    std::string name;
    for (char c; name.size() < 256 && in.get(c) && c != '\0';) name.push_back(c);
    return name;
  };
  // Names seen, with where: the C core reads the first of two attributes of one name and the C++
  // reader keeps the last, so a header naming one twice (a fuzzer's dataWindow made the C++
  // reader allocate 1.5 GiB for line buffers the core never checked) is refused.
  std::map<std::string, std::uintmax_t> seen;
  for (std::string name = read_name(); !name.empty() && in; name = read_name()) {
    const auto named_at = static_cast<std::uintmax_t>(in.tellg()) - name.size() - 1;
    if (const auto [it, fresh] = seen.emplace(name, named_at); !fresh)
      corrupt(file, "header attribute '" + name + "' is given twice (at bytes " +
                        std::to_string(it->second) + " and " + std::to_string(named_at) + ")");
    const std::string type = read_name();
    unsigned char b[4] = {};
    in.read(reinterpret_cast<char*>(b), 4);
    const auto length =
        static_cast<std::int32_t>(std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 |
                                  std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24);
    const auto at = static_cast<std::uintmax_t>(in.tellg());
    if (!in || length < 0 || static_cast<std::uintmax_t>(length) > size - at)
      corrupt(file, "header attribute '" + name + "' claims " + std::to_string(length) +
                        " bytes at byte " + std::to_string(at) + " of " + std::to_string(size));
    if (const int fixed = fixed_attribute_size(type); fixed >= 0 && length != fixed)
      corrupt(file, (std::ostringstream{} << "header attribute '" << name << "' of type " << type
                                          << " has " << length << " bytes at byte " << at
                                          << " instead of " << fixed)
                        .str());
    if (type == "preview") {
      // Width and height, then 4 bytes a pixel: the C++ reader allocates what they say.
      unsigned char wh[8] = {};
      in.read(reinterpret_cast<char*>(wh), 8);
      auto u32 = [&](int i) {
        return std::uint64_t{wh[i]} | std::uint64_t{wh[i + 1]} << 8 |
               std::uint64_t{wh[i + 2]} << 16 | std::uint64_t{wh[i + 3]} << 24;
      };
      if (!in || 8 + 4 * u32(0) * u32(4) != static_cast<std::uint64_t>(length))
        corrupt(file, "the preview image at byte " + std::to_string(at) + " does not fill the " +
                          std::to_string(length) + " bytes its header gives");
      in.seekg(length - 8, std::ios::cur);
    } else if (type == "chlist") {
      // The C++ reader reads channels up to the list's empty name, whatever the size says.
      std::string channel = read_name();
      for (; !channel.empty() && in; channel = read_name()) in.seekg(16, std::ios::cur);
      const auto used = static_cast<std::uintmax_t>(in.tellg()) - at;
      if (!in || used != static_cast<std::uintmax_t>(length))
        corrupt(file, "the channel list at byte " + std::to_string(at) + " does not fill the " +
                          std::to_string(length) + " bytes its header gives");
    } else {
      in.seekg(length, std::ios::cur);
    }
  }
  for (long long v : {window.min.x, window.min.y, window.max.x, window.max.y})
    if (v < -kMaxOrigin || v > kMaxOrigin)
      corrupt(file, "the data window's corner coordinate " + std::to_string(v) + " is beyond +-" +
                        std::to_string(kMaxOrigin));
  return size;
}

}  // namespace

Image read_exr(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": image file not found");
  const std::uintmax_t file_size = check_exr_header(file);
  // The C++ reader's own limits as well (its header check then refuses larger windows and tiles
  // before it sizes its line buffers); process-wide, set once.
  static const bool limited = [] {
    Imf::Header::setMaxImageSize(static_cast<int>(kMaxSide), static_cast<int>(kMaxSide));
    Imf::Header::setMaxTileSize(static_cast<int>(kMaxTileSide), static_cast<int>(kMaxTileSide));
    return true;
  }();
  (void)limited;
  try {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    const long long w = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long h = static_cast<long long>(window.max.y) - window.min.y + 1;
    // Refuse absurd sizes from a corrupt header before allocating.
    if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide)
      throw InputError(file.string() + ": OpenEXR data window of " + std::to_string(w) + "x" +
                       std::to_string(h) + " pixels is out of range (1 to 65536 per side)");
    long long channels = 0;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
      ++channels;
    const long long decoded = w * h * channels * static_cast<long long>(sizeof(float));
    if (decoded / kMaxExpansion > static_cast<long long>(file_size))
      corrupt(file, "its " + std::to_string(channels) + " channels of " + std::to_string(w) + "x" +
                        std::to_string(h) + " pixels would decode to " + std::to_string(decoded) +
                        " bytes, more than " + std::to_string(kMaxExpansion) +
                        " times the file's " + std::to_string(file_size) +
                        " bytes (save the image with ZIP compression if it is genuine)");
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
