// The shader array, shared by the raster units: `cores` SIMD cores; a quad holds a core
// ceil(lanes · alu_ops_per_quad / simd_lanes) cycles and completes `latency` cycles later; at
// most quads_in_flight quads between issue and completion. A triangle's AAS setup from setup
// (timing.setup.aas_on: shader_array) holds a core for its cycles and completes nothing; it is
// issued before quads, being the older work. Busy means every core is occupied
// (units.shader_array.core_utilization is the cores' mean).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/kernel/stats.hpp"
#include "sim/pipeline/timed/completion_wheel.hpp"
#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class ShaderArray final : public TimedUnit {
 public:
  // in and done: one FIFO per raster unit.
  ShaderArray(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, const TimingParams& p,
              std::vector<kernel::Fifo<QuadItem>*> in, std::vector<kernel::Fifo<Completion>*> done,
              kernel::Fifo<SetupJob>& jobs);

  // The unit's statistics and units.shader_array.core_utilization.
  void record_stats(stats::Registry& registry) const override;

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  const TimingParams& p_;
  std::vector<kernel::Fifo<QuadItem>*> in_;
  std::vector<kernel::Fifo<Completion>*> done_;
  kernel::Fifo<SetupJob>& jobs_;
  std::vector<kernel::Cycle> core_free_;  // per core: the first cycle it is free
  CompletionWheel finishing_;             // the completion cycles of the quads in flight
  std::size_t next_input_ = 0;
  std::uint64_t core_cycles_ = 0;
};

}  // namespace blursim::pipeline::timed
