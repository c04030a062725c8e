// Writes a trace file (traces/FORMAT.md). The trace is validated first, so the writer never
// produces a file the reader rejects; the same trace and options always give the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "traces/format/trace.hpp"
#include "traces/format/trace_error.hpp"

namespace blursim::traces {

struct WriteOptions {
  bool compress = true;  // zstd per chunk, kept only where it is smaller
  int zstd_level = 3;    // zstd's own default: fast to write, about as fast to read as level 19
};

// The file's bytes in memory.
std::vector<std::uint8_t> encode_trace(const Trace& trace, const WriteOptions& options = {});

// Writes under a temporary name beside `path` and renames it into place. Throws TraceError for an
// invalid trace and std::runtime_error (naming the path) when the file cannot be written.
void write_trace(const Trace& trace, const std::filesystem::path& path,
                 const WriteOptions& options = {});

}  // namespace blursim::traces
