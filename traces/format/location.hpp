// Where in a trace something is wrong: the file, the chunk, the object, the byte offset and the
// field. Every TraceError message is built here so that they all read alike:
//   scene.btrace: chunk DRAW #5 at file offset 4096 (frame 0, draw 2 'wheel'), payload byte 1234
//   (file offset 5362): field 'vertices[17].clip_open.w': is NaN; to fix: ...
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace blursim::traces {

struct ChunkRef {
  std::uint32_t type = 0;
  std::uint32_t index = 0;           // position among the file's chunks, from 0
  std::uint64_t header_offset = 0;   // file offset of the chunk header
  std::uint64_t payload_offset = 0;  // file offset of the stored bytes
  bool compressed = false;           // payload offsets then count in the decompressed payload
};

struct Location {
  std::string file = "<memory>";
  std::optional<ChunkRef> chunk;  // empty for a trace checked in memory (before writing)
  std::string object;             // e.g. "frame 0, draw 2 'wheel'"
};

// "<file>: chunk DRAW #5 at file offset 4096 (frame 0, draw 2)" — the prefix of every message.
std::string describe(const Location& where);

// Throws TraceError. payload_offset is the offset of the field inside the chunk payload, when the
// field is in a chunk; field may be empty; fix may be empty when there is nothing to suggest.
[[noreturn]] void fail(const Location& where, std::optional<std::uint64_t> payload_offset,
                       std::string_view field, std::string_view problem, std::string_view fix = {});

// Throws TraceError for a problem at a file offset outside any chunk payload (header, framing).
[[noreturn]] void fail_in_file(std::string_view file, std::uint64_t file_offset,
                               std::string_view what, std::string_view problem,
                               std::string_view fix = {});

}  // namespace blursim::traces
