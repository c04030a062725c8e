// The numbers of the trace file layout (traces/FORMAT.md): magic, version, chunk types, flags,
// record sizes and limits. The reader, the writer and the validator share them from here.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

#include "traces/format/trace.hpp"

namespace blursim::traces::spec {

static_assert(std::endian::native == std::endian::little,
              "the trace reader and writer copy little-endian arrays in bulk");

inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'B', 'L', 'T', 'R', '\r', '\n', 0x1a};
inline constexpr std::uint16_t kVersionMajor = 1;
inline constexpr std::uint16_t kVersionMinor = 0;

inline constexpr std::size_t kFileHeaderSize = 32;
inline constexpr std::size_t kChunkHeaderSize = 32;
inline constexpr std::size_t kChunkAlignment = 8;

// File header flags.
inline constexpr std::uint32_t kFileFlagCompressed = 1u << 0;
inline constexpr std::uint32_t kKnownFileFlags = kFileFlagCompressed;

// Chunk header flags.
inline constexpr std::uint32_t kChunkFlagZstd = 1u << 0;
inline constexpr std::uint32_t kChunkFlagOptional = 1u << 1;
inline constexpr std::uint32_t kKnownChunkFlags = kChunkFlagZstd | kChunkFlagOptional;

constexpr std::uint32_t fourcc(char a, char b, char c, char d) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24;
}
inline constexpr std::uint32_t kChunkTrace = fourcc('T', 'R', 'C', 'E');
inline constexpr std::uint32_t kChunkFrame = fourcc('F', 'R', 'A', 'M');
inline constexpr std::uint32_t kChunkTexture = fourcc('T', 'E', 'X', 'R');
inline constexpr std::uint32_t kChunkMaterials = fourcc('M', 'A', 'T', 'L');
inline constexpr std::uint32_t kChunkDraw = fourcc('D', 'R', 'A', 'W');

// The type as text for messages; bytes that are not printable ASCII appear as \xNN.
std::string fourcc_name(std::uint32_t type);

// Record sizes.
inline constexpr std::size_t kFrameRecordSize = 120;
inline constexpr std::size_t kTextureFixedSize = 20;
inline constexpr std::size_t kMaterialFixedSize = 48;
inline constexpr std::size_t kDrawFixedSize = 12;
inline constexpr std::size_t kVertexSize = 68;
inline constexpr std::size_t kIndexSize = 4;
inline constexpr std::size_t kStringMinSize = 4;

// Field offsets that messages cite.
inline constexpr std::size_t kVertexClipOpen = 0;
inline constexpr std::size_t kVertexClipClose = 16;
inline constexpr std::size_t kVertexNormal = 32;
inline constexpr std::size_t kVertexUv = 44;
inline constexpr std::size_t kVertexColor = 52;

// Limits (FORMAT.md). They stop a damaged field from asking for absurd memory or work.
inline constexpr std::uint32_t kMaxViewportSide = 16384;
inline constexpr std::uint32_t kMaxSpp = 4096;
inline constexpr std::uint32_t kMaxTextureSide = 16384;
inline constexpr std::uint64_t kMaxPayloadSize = std::uint64_t{1} << 34;
// A compressed payload gets at most this much memory up front; beyond it the buffer grows only as
// real decompressed output arrives, so a lying payload_size cannot make us allocate.
inline constexpr std::uint64_t kTrustedExpansion = 64;
inline constexpr std::uint64_t kTrustedSlack = std::uint64_t{1} << 20;
// The writer compresses chunks of at least this many payload bytes.
inline constexpr std::size_t kMinCompressedPayload = 64;

inline constexpr std::uint32_t kEffectMotion = 1u << 0;
inline constexpr std::uint32_t kEffectDefocus = 1u << 1;
inline constexpr std::uint32_t kKnownEffects = kEffectMotion | kEffectDefocus;

// Vertex arrays are copied in bulk, so the in-memory Vertex must be the 68-byte file record.
static_assert(sizeof(Vertex) == kVertexSize, "Vertex must have no padding");
static_assert(offsetof(Vertex, clip_open) == kVertexClipOpen &&
                  offsetof(Vertex, clip_close) == kVertexClipClose &&
                  offsetof(Vertex, normal) == kVertexNormal && offsetof(Vertex, uv) == kVertexUv &&
                  offsetof(Vertex, color) == kVertexColor,
              "Vertex fields must follow the file record");
static_assert(sizeof(std::uint32_t) == kIndexSize);

constexpr std::size_t padded4(std::size_t n) {
  return (n + 3) & ~std::size_t{3};
}
constexpr std::uint64_t padded8(std::uint64_t n) {
  return (n + 7) & ~std::uint64_t{7};
}
// Bytes a string of n bytes takes: the length, the bytes, the padding.
constexpr std::size_t string_size(std::size_t n) {
  return 4 + padded4(n);
}

}  // namespace blursim::traces::spec
