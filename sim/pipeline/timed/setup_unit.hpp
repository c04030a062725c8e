// Setup: a triangle costs setup.cycles_per_triangle, plus ceil(AAS ops / setup.alu_width) with
// timing.setup.aas_on: setup_alu (a culled one, one cycle); with aas_on: shader_array its AAS
// setup goes to the shader array as a job (and setup waits while that FIFO is full), whose
// result the mapper is assumed not to wait for (the queues between hide its latency). Then each
// raster unit owning some of its tiles gets the count of those tiles (sort-last,
// cache.raster_units).
#pragma once

#include <vector>

#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class Setup final : public TimedUnit {
 public:
  Setup(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed,
        kernel::Fifo<TriItem>& in, std::vector<kernel::Fifo<TileBatch>*> out,
        kernel::Fifo<SetupJob>& jobs);

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  Feed& feed_;
  kernel::Fifo<TriItem>& in_;
  std::vector<kernel::Fifo<TileBatch>*> out_;  // per raster unit
  kernel::Fifo<SetupJob>& jobs_;               // AAS setups for the shader array
  std::vector<UnitSpan> todo_;                 // the set-up triangle's tiles not yet handed on
  std::uint32_t job_ = 0;                      // its AAS setup not yet handed on (core cycles)
};

}  // namespace blursim::pipeline::timed
