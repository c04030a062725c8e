// The timed pipeline (MODEL.md §9), trace-driven: a WorkObserver that the functional driver tells
// every unit's work in rasterization order, and that attaches cycles to it on the discrete-event
// kernel (sim/kernel). The functional models decide everything functional (coverage, depth, the
// cache's hits and misses); the timed units only decide when each piece of work happens. So a
// timed run's functional statistics and image are those of a functional run of the same config,
// by construction; the quads in flight are the mapper's (mapper.hpp), not the cache's.
//
// The units, one clock, each arrow a bounded FIFO with a latency (names as in stats.json), each
// unit in its own file (its costs described there), on the records of work_records.hpp:
//
//   input_assembler -> setup -> rasterizer_u -> depth_u -> mapper_u -> rop
//                                  (one of each per raster unit)     |  ^
//                                                        shader_array (shared; completions)
//
//   input_assembler.hpp, setup_unit.hpp, rasterizer_unit.hpp, depth_unit.hpp, mapper.hpp,
//   shader_array.hpp, rop.hpp; this file wires them and drives the engine.
//
// Memory stays bounded: the work of complete triangles is queued, and the engine runs in slices
// whenever more than a bound of work is queued, each slice short enough that the input assembler
// cannot run out of queued triangles within it (so no artificial bubble enters the timing); the
// rest runs at frame_done. Only a single triangle with a huge number of lookups is held whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/kernel/stats.hpp"
#include "sim/pipeline/timed/timing_params.hpp"
#include "sim/pipeline/work_observer.hpp"

namespace blursim::pipeline::timed {

class TimedPipeline final : public WorkObserver {
 public:
  explicit TimedPipeline(const TimingParams& params);
  ~TimedPipeline() override;
  TimedPipeline(const TimedPipeline&) = delete;
  TimedPipeline& operator=(const TimedPipeline&) = delete;

  void triangle(const TriangleWork& w) override;
  void lookup(const LookupWork& w) override;
  void tile(const TileWork& w) override;
  void frame_done() override;

  const WorkTotals& totals() const;
  std::uint64_t cycles() const;
  double frame_time_ms() const;
  std::uint64_t events() const;
  // The stage whose busiest unit has the highest busy share, and that share.
  Stage bottleneck() const;
  double bottleneck_share() const;
  std::uint64_t hits_on_pending() const;

  // cycles.total, frame_time_ms, kernel.*, units.<name>.{busy,starved,blocked,utilization},
  // fifos.<name>.*, cycles.bottleneck(_share), timing.*, sim.events, sim.cycles_per_second.
  void record_stats(stats::Registry& registry, double wall_seconds) const;
  // With params.timeline: writes the timeline (Chrome trace events). Throws if there is none.
  void write_timeline(const std::filesystem::path& file) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Declares the timed statistics (of one raster unit) for `blursim info`.
void declare_timing_statistics(stats::Registry& registry);

}  // namespace blursim::pipeline::timed
