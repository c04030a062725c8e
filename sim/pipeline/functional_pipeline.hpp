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
// cache.across_frames: carry, the memoization caches of the run (caches[0]) and of each variant
// (caches[1 + v]; those of the stacked ones in `stacks`, per shading group, theirs holding only
// draw_base).
struct FrameCarry {
  std::optional<SampleBuffers> buffers;
  std::vector<CarriedCaches> caches;
  std::vector<CarriedStacks> stacks;  // per shading group: its stacked variants' caches
  std::unique_ptr<RasterLoop::InFlight> raster_chunks;  // their memory, reused
};

// Another run of the same frames that differs from the main one only in its memoization caches
// and its shading (config::shared_raster_mismatch checks). Runs that shade alike form a shading
// group (config::shading_leaders): the main run's, or one led by the first variant that shades
// unlike the runs before it. A leader finds its group's lookups and shades all its colours into
// an image of its own. Every other run of a group is a cache variant of its leader: its mapper
// sees the leader's lookups in the same order and counts its own shading.*, cache.* and aas.*
// statistics, heat map and cache trace; its image is the leader's unless a triangle with no
// shading space made a colour depend on the cache (ColourWork), and its shading.unique_quads is
// the leader's. Every variant's frame.*, raster.* and depth.* are the main run's
// (Registry::add_counters_from copies them once all frames are rendered).
struct RunVariant {
  const config::RunConfig* config = nullptr;
  PipelineStats* stats = nullptr;
  std::ostream* cache_trace = nullptr;
  WorkObserver* observer = nullptr;
  io::Image heatmap;  // out: the frame's, as FrameImages::heatmap
  io::Image image;    // out: the frame's if it differs from its leader's (a leader's always)
};

// Renders `frame` as `config` asks. `cache_trace`, when given, receives one CSV line per cache
// access; `observer`, when given, is told the work of every unit in order (work_observer.hpp);
// `carry`, when given, keeps the sample pattern for the next frame; each of `variants` is shaded
// alongside (the frame is rasterized once for all; it must keep the order of its first frame).
// Throws InternalError when an invariant of MODEL.md §8 fails.
FrameImages render_frame(const config::RunConfig& config, const traces::Frame& frame,
                         PipelineStats& stats, std::ostream* cache_trace,
                         const ProgressFn& progress, WorkObserver* observer = nullptr,
                         FrameCarry* carry = nullptr, std::span<RunVariant> variants = {});

// Final derived statistics (rates) and the invariants, once all frames are rendered.
void finish_statistics(const config::RunConfig& config, PipelineStats& stats);

}  // namespace blursim::pipeline
