// The ROP: writes rop.samples_per_cycle samples per cycle from every raster unit's mapper.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/kernel/stats.hpp"
#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class Rop final : public TimedUnit {
 public:
  // in: one FIFO per raster unit.
  Rop(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t rate,
      std::vector<kernel::Fifo<Samples>*> in);

  // timing.rop_samples (with the timing totals, apart from the unit's own statistics).
  void record_samples(stats::Registry& registry) const;

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  std::uint32_t rate_;
  std::vector<kernel::Fifo<Samples>*> in_;
  std::uint32_t partial_ = 0;  // samples of the batch being written
  std::size_t next_input_ = 0;
  std::uint64_t samples_ = 0;
};

}  // namespace blursim::pipeline::timed
