// The statistics every run registers (MODEL.md §8). Each pipeline component adds its own here
// through its declare function, so `blursim info` lists exactly what a run writes.
#pragma once

#include "sim/kernel/stats.hpp"

namespace blursim::pipeline {

// Simulator-level statistics, filled at the end of a run.
struct SimStats {
  stats::Value& wall_seconds;
  stats::Counter& peak_rss_bytes;
  stats::Value& samples_per_second;
  stats::Counter& memory_estimate_bytes;
  stats::Counter& threads;
  stats::Counter& runs_in_process;
};
SimStats declare_sim_stats(stats::Registry& registry);

// Declares every statistic a run can produce, in the order stats.json lists them.
void declare_all_statistics(stats::Registry& registry);

}  // namespace blursim::pipeline
