#include "traces/import/image_check.hpp"

#include <array>
#include <cstring>

#include <stb/stb_image.h>

namespace blursim::traces::gltf {
namespace {

// The 12-byte file identifier of KTX 2.0 («KTX 20»\r\n\x1A\n).
constexpr std::array<unsigned char, 12> ktx2_identifier = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                           0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

constexpr std::array<unsigned char, 8> png_signature = {0x89, 'P',  'N',  'G',
                                                        0x0D, 0x0A, 0x1A, 0x0A};
constexpr std::array<unsigned char, 3> jpeg_start = {0xFF, 0xD8, 0xFF};

bool starts_with(const unsigned char* bytes, const std::size_t size, const auto& prefix) {
  return size >= prefix.size() && std::memcmp(bytes, prefix.data(), prefix.size()) == 0;
}

// Why a PNG's chunks do not fit its bytes, or empty: stb_image grows its buffer to the length an
// IDAT chunk claims before it reads the chunk, so one damaged length would have it allocate
// gigabytes. Each chunk is a 4-byte length, a 4-byte type, the data and a 4-byte CRC.
std::string png_chunk_problem(const unsigned char* bytes, const std::size_t size) {
  std::size_t at = png_signature.size();
  while (at < size) {
    if (size - at < 12) return "its chunk at byte " + std::to_string(at) + " is cut off";
    const std::uint32_t length = std::uint32_t{bytes[at]} << 24 |
                                 std::uint32_t{bytes[at + 1]} << 16 |
                                 std::uint32_t{bytes[at + 2]} << 8 | std::uint32_t{bytes[at + 3]};
    if (length > size - at - 12) {
      return "its chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
             " bytes, more than the image's " + std::to_string(size) +
             "; the image is corrupt or truncated";
    }
    if (std::memcmp(bytes + at + 4, "IEND", 4) == 0) return {};
    at += 12 + length;
  }
  return "it ends before its IEND chunk; the image is corrupt or truncated";
}

// Why an image's header rules it out, or empty: stb_image allocates its output (and its inflate
// buffer) at the size the header claims before it reads a pixel.
std::string oversized_image(const unsigned char* bytes, const int size) {
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_memory(bytes, size, &width, &height, &channels) != 1) return {};
  const std::uint64_t channel_bytes = stbi_is_16_bit_from_memory(bytes, size) == 1 ? 2 : 1;
  const std::uint64_t decoded = static_cast<std::uint64_t>(width) *
                                static_cast<std::uint64_t>(height) *
                                static_cast<std::uint64_t>(channels) * channel_bytes;
  const std::string claim = "its header claims " + std::to_string(width) + " x " +
                            std::to_string(height) + " pixels of " + std::to_string(channels) +
                            " channels (" + std::to_string(decoded >> 20) + " MiB decoded)";
  if (decoded > kMaxDecodedImageBytes) {
    return claim + ", more than the importer decodes (256 MiB); scale the texture down";
  }
  if (decoded > kMaxImageExpansion * static_cast<std::uint64_t>(size)) {
    return claim + " from " + std::to_string(size) +
           " bytes, more than any PNG or JPEG expands to; the image is corrupt or truncated";
  }
  return {};
}

}  // namespace

std::string image_problem(const std::span<const unsigned char> image) {
  const unsigned char* bytes = image.data();
  const std::size_t size = image.size();
  if (starts_with(bytes, size, ktx2_identifier)) {
    return "it is a KTX2 image (KHR_texture_basisu), which this importer cannot decode; "
           "re-export the model with PNG or JPEG textures";
  }
  const bool png = starts_with(bytes, size, png_signature);
  if (!png && !starts_with(bytes, size, jpeg_start)) {
    return "it could not be decoded: it is neither a PNG nor a JPEG image (glTF 2.0 allows only "
           "these)";
  }
  if (png) {
    if (std::string why = png_chunk_problem(bytes, size); !why.empty()) return why;
  }
  // stb_image takes an int size; glTF buffers are read into memory, so this is a bound, not a cut
  if (size > static_cast<std::size_t>(INT32_MAX)) return "it is over 2 GiB";
  return oversized_image(bytes, static_cast<int>(size));
}

}  // namespace blursim::traces::gltf
