// Setup: a triangle costs setup.cycles_per_triangle + ceil(AAS ops / setup.alu_width) (a culled
// one, one cycle); then each raster unit owning some of its tiles gets the count of those tiles
// (sort-last, cache.raster_units).
#pragma once

#include <vector>

#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class Setup final : public TimedUnit {
 public:
  Setup(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed,
        kernel::Fifo<TriItem>& in, std::vector<kernel::Fifo<TileBatch>*> out);

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  Feed& feed_;
  kernel::Fifo<TriItem>& in_;
  std::vector<kernel::Fifo<TileBatch>*> out_;  // per raster unit
  std::vector<UnitSpan> todo_;                 // the set-up triangle's tiles not yet handed on
};

}  // namespace blursim::pipeline::timed
