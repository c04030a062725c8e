#include "sim/pipeline/timed/rasterizer_unit.hpp"

#include "sim/kernel/stages.hpp"

namespace blursim::pipeline::timed {

Rasterizer::Rasterizer(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t,
                       std::uint32_t units, std::uint32_t unit, const TimingParams& p, Feed& feed,
                       kernel::Fifo<TileBatch>& in, kernel::Fifo<DepthItem>& out)
    : TimedUnit(e, unit_name(Stage::rasterizer, unit, units), c, t, Stage::rasterizer),
      p_(p),
      tiles_(feed.tiles[unit]),
      in_(in),
      out_(out) {
  in.set_consumer(*this);
  out.set_producer(*this);
}

kernel::Next Rasterizer::work(kernel::Cycle now) {
  if (remaining_ == 0) {
    if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
    remaining_ = in_.pop().tiles;
  }
  const TileRecord& t = tiles_.front();
  const kernel::Cycle cost = p_.raster_cost(t.tests);
  if (t.covered > 0) {
    if (!out_.can_push()) return kernel::wait_for_output(*this, out_);
    out_.push(DepthItem{t.covered, t.passed}, time_of(now + cost));
  }
  tiles_.pop_front();
  --remaining_;
  if (remaining_ == 0 && !in_.head_visible()) return busy_then(cost, starved());
  return busy_for(cost);
}

}  // namespace blursim::pipeline::timed
