// The functional driver: renders one frame of a trace through the models in pipeline order
// (setup -> 5D rasterizer -> early depth -> shading mapper with the memoization cache -> shaders
// -> per-sample colour -> resolve), with no clock. It counts every statistic of MODEL.md §8 and
// reports its work, in order, to an observer: the timed pipeline attaches cycles to that stream.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "sim/config/run_config.hpp"
#include "sim/io/image.hpp"
#include "sim/pipeline/pipeline_stats.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"
#include "sim/pipeline/work_observer.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

struct FrameImages {
  io::Image image;          // R, G, B (linear)
  io::Image heatmap;        // "invocations": shader invocations attributed to the pixel that missed
  io::Image sample_counts;  // "samples": covered samples per pixel
};

// Called now and then with the fraction of triangles done.
using ProgressFn = std::function<void(double fraction)>;

// What a frame leaves for the next: its sample buffers, whose pattern the next frame reuses when
// it has the same size, pattern settings and effects (SampleBuffers::for_frame; in binned
// rendering only their memory, each bin's pattern being drawn when it is held); the raster
// loop's chunks in flight (their memory: RasterLoop::InFlight); and with
// cache.across_frames: carry, the memoization caches of the run (caches[0]) and of each cache
// variant (caches[1 + v]; those of the stacked ones in `stacks`, theirs holding only draw_base).
struct FrameCarry {
  std::optional<SampleBuffers> buffers;
  std::vector<CarriedCaches> caches;
  CarriedStacks stacks;  // the stacked variants' caches, when they carry theirs
  std::unique_ptr<RasterLoop::InFlight> raster_chunks;  // their memory, reused
};

// Another run of the same frames that differs from the main one only in its memoization caches
// (cache.capacity_quads, cache.ways, cache.policy: config::cache_variant_mismatch checks): its
// mapper sees the same lookups in the same order as the main run's and counts its own shading.*,
// cache.* and aas.* statistics, heat map and cache trace. Its image is the main run's unless a
// triangle with no shading space made a colour depend on the cache (ColourWork), and its
// frame.*, raster.*, depth.* and shading.unique_quads are the main run's
// (Registry::add_counters_from copies them once all frames are rendered).
struct CacheVariant {
  const config::RunConfig* config = nullptr;
  PipelineStats* stats = nullptr;
  std::ostream* cache_trace = nullptr;
  WorkObserver* observer = nullptr;
  io::Image heatmap;  // out: the frame's, as FrameImages::heatmap
  io::Image image;    // out: the frame's if it differs from the main run's, else empty
};

// Renders `frame` as `config` asks. `cache_trace`, when given, receives one CSV line per cache
// access; `observer`, when given, is told the work of every unit in order (work_observer.hpp);
// `carry`, when given, keeps the sample pattern for the next frame; each of `variants` is shaded
// alongside (the frame is rasterized once for all).
// Throws InternalError when an invariant of MODEL.md §8 fails.
FrameImages render_frame(const config::RunConfig& config, const traces::Frame& frame,
                         PipelineStats& stats, std::ostream* cache_trace,
                         const ProgressFn& progress, WorkObserver* observer = nullptr,
                         FrameCarry* carry = nullptr, std::span<CacheVariant> variants = {});

// Final derived statistics (rates) and the invariants, once all frames are rendered.
void finish_statistics(const config::RunConfig& config, PipelineStats& stats);

}  // namespace blursim::pipeline
