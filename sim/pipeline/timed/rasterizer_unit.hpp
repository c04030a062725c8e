// A raster unit's rasterizer: a tile costs max(1, ceil(sample tests / rate)); tiles with covered
// samples go to the depth unit.
#pragma once

#include <cstdint>
#include <deque>

#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class Rasterizer final : public TimedUnit {
 public:
  Rasterizer(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
             std::uint32_t unit, const TimingParams& p, Feed& feed, kernel::Fifo<TileBatch>& in,
             kernel::Fifo<DepthItem>& out);

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  const TimingParams& p_;
  std::deque<TileRecord>& tiles_;  // this raster unit's
  kernel::Fifo<TileBatch>& in_;
  kernel::Fifo<DepthItem>& out_;
  std::uint32_t remaining_ = 0;  // tiles of the current batch
};

}  // namespace blursim::pipeline::timed
