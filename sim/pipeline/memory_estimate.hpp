// The memory a run needs, estimated from its config and trace before a frame is allocated, so
// that a run too big for the machine is refused with the keys that drive it (exit 2) instead of
// ending in std::bad_alloc or the kernel's out-of-memory killer. The estimate counts the
// containers render_frame allocates (sizeof of the very types it stores), so it follows the code:
//   per visibility sample   Sample5D + SampleBins + depth + colour         (sample_buffers.hpp),
//                           of those held at once: all, or one band of raster.bin_rows
//   per triangle            the raster loop's lists of the frame's and the band's triangles
//   per pixel               heat and count maps, the resolve's accumulators and result, the images
//   per texel               the decoded mip chain (4/3 of level 0, RGBA float)
//   the raster loop         its chunks in flight, at most about 75 MB  (raster_loop.hpp)
//   the caches              per raster unit and entry: key, shaded colours, index (memo_cache.hpp)
//   the trace itself        vertices, indices and texels, resident for the whole run
// Frames are rendered one at a time, so the largest frame counts.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "sim/config/run_config.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// The size a frame is rendered at: frame.* where set, else the trace's own; and the rows whose
// samples are held at once: one bin of raster.bin_rows, or every row in immediate mode.
struct FrameSize {
  std::uint32_t width = 0, height = 0, spp = 0;
  std::uint32_t band_rows = 0;
};
FrameSize frame_size(const config::RunConfig& config, const traces::Frame& frame);

struct MemoryEstimate {
  std::uint64_t bytes = 0;             // the whole run's peak, estimated
  std::uint64_t bytes_per_sample = 0;  // the per-sample part, per visibility sample held
  std::uint64_t held_samples = 0;      // of the largest frame, those held at once
  std::uint64_t trace_bytes = 0;       // the trace's vertices, indices and texels
  FrameSize largest;                   // the frame with the most visibility samples
};
MemoryEstimate estimate_memory(const config::RunConfig& config, const traces::Trace& trace);
// What variants (functional_pipeline.hpp, RunVariant) add to the `main` run they are shaded
// alongside: each one's heat map (and the image of it) of the largest frame and its caches; those
// whose caches are stackable (shading_mapper.hpp, CarriedStacks) their group's shared stacks
// instead, as deep as the largest capacity among them, and each one's shaded colours at every
// slot of them; a group's leader also its colours of a band's samples, its lookups of the hits
// in flight and its image.
std::uint64_t variants_bytes(const config::RunConfig& main,
                             std::span<const config::RunConfig* const> variants,
                             const traces::Trace& trace);

// The memory this process may use: the smaller of the available memory (MemAvailable of
// /proc/meminfo) and a cgroup limit (/sys/fs/cgroup/memory.max); nullopt if neither is readable.
std::optional<std::uint64_t> available_memory_bytes();

// Throws UsageError when `estimate` exceeds `limit`, naming the keys that drive the estimate and
// `limit_source` (where the limit came from), with the fix.
void refuse_if_too_big(const MemoryEstimate& estimate, std::uint64_t limit,
                       const std::string& limit_source);

// "1.5 GiB", "812 MiB", "640 KiB", "12 bytes".
std::string format_bytes(std::uint64_t bytes);
// "8G", "512M", "64k", "1000" (bytes; K, M, G, T in powers of 1024, an optional "iB" or "B").
// Throws UsageError naming `what` for anything else.
std::uint64_t parse_bytes(const std::string& text, const std::string& what);

}  // namespace blursim::pipeline
