// The timed pipeline (MODEL.md §9), trace-driven: a WorkObserver that the functional driver tells
// every unit's work in rasterization order, and that attaches cycles to it on the discrete-event
// kernel (sim/kernel). The functional models decide everything functional (coverage, depth, the
// cache's hits and misses); the timed units only decide when each piece of work happens. So a
// timed run's functional statistics and image are those of a functional run of the same config,
// by construction, and pending entries never change eviction (the cache is the functional one;
// MODEL.md §9 allows the difference only the other way round).
//
// The units, one clock, each arrow a bounded FIFO with a latency (names as in stats.json):
//
//   input_assembler -> setup -> rasterizer_u -> depth_u -> mapper_u -> rop
//                                  (one of each per raster unit)     |  ^
//                                                        shader_array (shared; completions)
//
//   input_assembler  takes triangles at timing.input_assembler.triangles_per_cycle.
//   setup            a triangle costs setup.cycles_per_triangle + ceil(AAS ops / setup.alu_width)
//                    (a culled one, one cycle), then hands each raster unit owning some of its
//                    tiles the count of those tiles (sort-last, cache.raster_units).
//   rasterizer_u     a tile costs max(1, ceil(sample tests / rate)); tiles with covered samples
//                    go to the depth unit.
//   depth_u          max(1, ceil(covered / rate)) per tile; passed samples go to the mapper.
//   mapper_u         up to lookups_per_cycle lookups per cycle, in order. A hit sends its sample
//                    to the ROP hit_latency cycles later. A miss takes a pending entry (at
//                    pending_limit the mapper stalls) and sends the quad to the shader array. A
//                    hit on a quad the shaders have not finished (timing.hits_on_pending) does not
//                    stall the mapper: its sample waits with the pending entry, and goes to the
//                    ROP with the miss's sample when the quad's completion comes back and frees
//                    the entry.
//   shader_array     `cores` SIMD cores; a quad holds a core ceil(lanes · alu_ops_per_quad /
//                    simd_lanes) cycles and completes `latency` cycles later; at most
//                    quads_in_flight quads between issue and completion. Busy means every core is
//                    occupied (units.shader_array.core_utilization is the cores' mean).
//   rop              writes rop.samples_per_cycle samples per cycle from every input.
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
