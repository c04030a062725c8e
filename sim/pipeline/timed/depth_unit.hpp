// A raster unit's depth unit: max(1, ceil(covered / rate)) cycles per tile; the samples that pass
// go to the mapper.
#pragma once

#include <cstdint>

#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class DepthUnit final : public TimedUnit {
 public:
  DepthUnit(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
            std::uint32_t unit, const TimingParams& p, kernel::Fifo<DepthItem>& in,
            kernel::Fifo<LookupBatch>& out);

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  const TimingParams& p_;
  kernel::Fifo<DepthItem>& in_;
  kernel::Fifo<LookupBatch>& out_;
};

}  // namespace blursim::pipeline::timed
