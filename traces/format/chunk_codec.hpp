// Chunk framing (traces/FORMAT.md, "Chunk header"): the 32-byte header, CRC32 and zstd. The reader
// and the writer both go through here, so the framing rules live in one place.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "traces/format/location.hpp"

namespace blursim::traces {

struct ChunkHeader {
  std::uint32_t type = 0;
  std::uint32_t flags = 0;
  std::uint64_t stored_size = 0;
  std::uint64_t payload_size = 0;
  std::uint32_t payload_crc32 = 0;
  std::uint32_t header_crc32 = 0;  // as read; encode_chunk_header computes it
};

std::uint32_t crc32_of(std::span<const std::uint8_t> bytes);

// Writes the 32 header bytes, computing header_crc32 over the first 28.
void encode_chunk_header(const ChunkHeader& header, std::uint8_t* out);
ChunkHeader decode_chunk_header(const std::uint8_t* in);

// zstd contexts, reused across chunks (and across files by whoever keeps them).
class ZstdCompressor {
 public:
  // Throws TraceError for a level outside zstd's range.
  explicit ZstdCompressor(int level);
  ~ZstdCompressor();
  ZstdCompressor(const ZstdCompressor&) = delete;
  ZstdCompressor& operator=(const ZstdCompressor&) = delete;
  // Appends the compressed frame of `payload` to `out`.
  void compress(std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out);

 private:
  void* context_;
  int level_;
};

// A decompressed payload, allocated without zero-filling: every byte is overwritten by zstd.
struct PayloadBuffer {
  std::unique_ptr<std::uint8_t[]> data;
  std::uint64_t size = 0;
};

// Decompresses one chunk's stored bytes, which must be one zstd frame recording a content size
// equal to payload_size. Memory grows with real output only (FORMAT.md, "Validation on load").
PayloadBuffer decompress_payload(std::span<const std::uint8_t> stored, std::uint64_t payload_size,
                                 const Location& where);

}  // namespace blursim::traces
