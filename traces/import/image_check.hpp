// What the glTF importer checks of an encoded image before stb_image (through tinygltf) decodes
// it: stb_image allocates at the sizes a file claims before it reads the data behind them, so a
// few damaged bytes could have it allocate gigabytes, and it would decode a truncated JPEG in
// full from zeros.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace blursim::traces::gltf {

// The largest image the importer decodes: 256 MiB of pixels (8192 x 8192 RGBA at 8 bits).
inline constexpr std::uint64_t kMaxDecodedImageBytes = std::uint64_t{256} << 20;
// Decoded pixels at most this many times the image's bytes: above deflate's best ratio (1032:1),
// which bounds PNG, and above baseline and progressive JPEG's (one Huffman bit at least per 8x8
// block and component: at most 1024:1 with 4:2:0 chroma), so no real image is refused by it.
inline constexpr std::uint64_t kMaxImageExpansion = 1100;

// Why `bytes` must not be decoded, as the end of "image N is unusable: ...", or empty: a KTX2
// image (KHR_texture_basisu); neither PNG nor JPEG (glTF 2.0 allows only these, so stb_image's
// other decoders are never reached); a PNG whose chunks overrun its bytes; a header claiming
// more pixels than kMaxDecodedImageBytes, or than kMaxImageExpansion times the bytes.
std::string image_problem(std::span<const unsigned char> bytes);

}  // namespace blursim::traces::gltf
