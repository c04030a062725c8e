#include "sim/pipeline/run_statistics.hpp"

#include "sim/pipeline/pipeline_stats.hpp"
#include "sim/pipeline/timed/timed_pipeline.hpp"
#include "sim/pipeline/timed/timing_params.hpp"

namespace blursim::pipeline {

SimStats declare_sim_stats(stats::Registry& r) {
  return SimStats{
      r.value("sim.wall_seconds", "s", "wall-clock time of the simulation, load to last output"),
      r.counter("sim.peak_rss_bytes", "bytes", "peak resident memory of the simulator process"),
      r.value("sim.samples_per_second", "samples/s",
              "visibility samples simulated per wall-clock second (frame.samples / wall time)"),
      r.counter("sim.memory_estimate_bytes", "bytes",
                "the memory the run was estimated to need before it started (memory_estimate.hpp); "
                "a run whose estimate exceeds the memory it may use is refused"),
      r.counter("sim.threads", "threads",
                "host threads of the order-independent work (run --threads; no result depends on "
                "it)"),
      r.counter("sim.runs_in_process", "runs",
                "runs made from this process's one rasterization: 1, or more with run --variants, "
                "whose runs share sim.wall_seconds, sim.peak_rss_bytes and "
                "sim.memory_estimate_bytes"),
  };
}

void declare_all_statistics(stats::Registry& registry) {
  PipelineStats pipeline(registry);
  declare_sim_stats(registry);
  // cycles.estimate in both timing modes; the timed model's statistics (of one raster unit) in
  // cycle mode only.
  const timed::TimingParams placeholder;  // the defaults
  timed::record_estimate(registry, timed::WorkTotals(placeholder));
  timed::declare_timing_statistics(registry);
}

}  // namespace blursim::pipeline
