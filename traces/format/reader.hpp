// Reads a trace file (traces/FORMAT.md) into memory, validating every byte on the way: any
// problem is a TraceError naming the file, the chunk, the byte offset and the field.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "traces/format/trace.hpp"
#include "traces/format/trace_error.hpp"

namespace blursim::traces {

// What the file looked like on disk, for `blursim trace info`.
struct TraceFileInfo {
  std::uint64_t file_size = 0;
  std::uint16_t version_major = 0;
  std::uint16_t version_minor = 0;
  std::uint32_t file_flags = 0;
  std::uint32_t chunk_count = 0;
  std::uint32_t compressed_chunks = 0;
  std::uint32_t skipped_chunks = 0;  // unknown optional chunks
  std::uint64_t stored_bytes = 0;    // chunk payloads as stored
  std::uint64_t payload_bytes = 0;   // chunk payloads decompressed
  bool compressed() const { return compressed_chunks > 0; }
};

// A missing or unreadable file is a TraceError too (bad input, exit code 3).
Trace read_trace(const std::filesystem::path& path, TraceFileInfo* info = nullptr);

// The same from bytes in memory; `name` stands for the file in messages.
Trace decode_trace(std::span<const std::uint8_t> bytes, std::string_view name,
                   TraceFileInfo* info = nullptr);

}  // namespace blursim::traces
