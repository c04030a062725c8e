// Byte-level tools for damaging trace files on purpose, written from traces/FORMAT.md rather than
// from the reader, so they double as a check of the specification: walk the chunks, patch a
// field, recompute the CRCs, assemble a file from chunk payloads.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <zlib.h>

namespace blursim::traces::test {

using Bytes = std::vector<std::uint8_t>;

template <typename T>
T peek(const Bytes& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}
template <typename T>
void poke(Bytes& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

inline std::uint32_t crc(const std::uint8_t* data, std::size_t n) {
  return static_cast<std::uint32_t>(crc32_z(0, data, n));
}

inline std::string fourcc_text(std::uint32_t type) {
  return std::string(reinterpret_cast<const char*>(&type), 4);
}

struct ChunkView {
  std::size_t header;   // file offset of the chunk header
  std::size_t payload;  // file offset of the stored bytes
  std::string type;
  std::uint32_t flags;
  std::uint64_t stored_size;
  std::uint64_t payload_size;
};

inline std::vector<ChunkView> list_chunks(const Bytes& bytes) {
  std::vector<ChunkView> chunks;
  const auto count = peek<std::uint32_t>(bytes, 24);
  std::size_t at = 32;
  for (std::uint32_t i = 0; i < count; ++i) {
    ChunkView c{at,
                at + 32,
                fourcc_text(peek<std::uint32_t>(bytes, at)),
                peek<std::uint32_t>(bytes, at + 4),
                peek<std::uint64_t>(bytes, at + 8),
                peek<std::uint64_t>(bytes, at + 16)};
    chunks.push_back(c);
    at = (c.payload + c.stored_size + 7) & ~std::size_t{7};
  }
  return chunks;
}

// The n-th chunk (from 0) of a type.
inline ChunkView find_chunk(const Bytes& bytes, const std::string& type, int nth = 0) {
  for (const ChunkView& c : list_chunks(bytes)) {
    if (c.type == type && nth-- == 0) return c;
  }
  throw std::runtime_error("no chunk " + type);
}

// Recomputes every CRC after a deliberate edit, so the edit reaches the validation behind them.
inline void reseal(Bytes& bytes) {
  for (const ChunkView& c : list_chunks(bytes)) {
    poke(bytes, c.header + 24, crc(bytes.data() + c.payload, c.stored_size));
    poke(bytes, c.header + 28, crc(bytes.data() + c.header, 28));
  }
  poke(bytes, 28, crc(bytes.data(), 28));
}

struct RawChunk {
  std::string type;
  std::uint32_t flags = 0;
  Bytes payload;
};

// An uncompressed file of the given chunks and version, per FORMAT.md.
inline Bytes assemble(const std::vector<RawChunk>& chunks, std::uint16_t major = 1,
                      std::uint16_t minor = 0) {
  Bytes out(32, 0);
  const std::uint8_t magic[8] = {0x89, 'B', 'L', 'T', 'R', '\r', '\n', 0x1a};
  std::memcpy(out.data(), magic, 8);
  for (const RawChunk& c : chunks) {
    const std::size_t header = out.size();
    out.resize(header + 32, 0);
    std::memcpy(out.data() + header, c.type.data(), 4);
    poke(out, header + 4, c.flags);
    poke(out, header + 8, std::uint64_t{c.payload.size()});
    poke(out, header + 16, std::uint64_t{c.payload.size()});
    out.insert(out.end(), c.payload.begin(), c.payload.end());
    out.resize((out.size() + 7) & ~std::size_t{7}, 0);
  }
  poke(out, 8, major);
  poke(out, 10, minor);
  poke(out, 12, std::uint32_t{0});
  poke(out, 16, std::uint64_t{out.size()});
  poke(out, 24, static_cast<std::uint32_t>(chunks.size()));
  reseal(out);
  return out;
}

// The chunks of an uncompressed file, for reassembly with changes.
inline std::vector<RawChunk> split(const Bytes& bytes) {
  std::vector<RawChunk> chunks;
  for (const ChunkView& c : list_chunks(bytes)) {
    chunks.push_back(
        {c.type, c.flags,
         Bytes(bytes.begin() + static_cast<std::ptrdiff_t>(c.payload),
               bytes.begin() + static_cast<std::ptrdiff_t>(c.payload + c.stored_size))});
  }
  return chunks;
}

inline void write_bytes(const std::filesystem::path& path, const Bytes& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

}  // namespace blursim::traces::test
