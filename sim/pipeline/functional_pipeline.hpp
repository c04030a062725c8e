// The functional driver: renders one frame of a trace through the models in pipeline order
// (setup -> 5D rasterizer -> early depth -> shading mapper with the memoization cache -> shaders
// -> per-sample colour -> resolve), with no clock. It counts every statistic of MODEL.md §8 and
// reports its work, in order, to an observer: the timed pipeline attaches cycles to that stream.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <vector>

#include "sim/config/run_config.hpp"
#include "sim/io/image.hpp"
#include "sim/pipeline/pipeline_stats.hpp"
#include "sim/pipeline/sample_buffers.hpp"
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
// it has the same size, pattern settings and effects (SampleBuffers::for_frame).
struct FrameCarry {
  std::optional<SampleBuffers> buffers;
};

// Renders `frame` as `config` asks. `cache_trace`, when given, receives one CSV line per cache
// access; `observer`, when given, is told the work of every unit in order (work_observer.hpp);
// `carry`, when given, keeps the sample pattern for the next frame.
// Throws InternalError when an invariant of MODEL.md §8 fails.
FrameImages render_frame(const config::RunConfig& config, const traces::Frame& frame,
                         PipelineStats& stats, std::ostream* cache_trace,
                         const ProgressFn& progress, WorkObserver* observer = nullptr,
                         FrameCarry* carry = nullptr);

// Final derived statistics (rates) and the invariants, once all frames are rendered.
void finish_statistics(const config::RunConfig& config, PipelineStats& stats);

}  // namespace blursim::pipeline
