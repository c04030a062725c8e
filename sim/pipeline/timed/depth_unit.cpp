#include "sim/pipeline/timed/depth_unit.hpp"

#include "sim/kernel/stages.hpp"

namespace blursim::pipeline::timed {

DepthUnit::DepthUnit(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t,
                     std::uint32_t units, std::uint32_t unit, const TimingParams& p,
                     kernel::Fifo<DepthItem>& in, kernel::Fifo<LookupBatch>& out)
    : TimedUnit(e, unit_name(Stage::depth, unit, units), c, t, Stage::depth),
      p_(p),
      in_(in),
      out_(out) {
  in.set_consumer(*this);
  out.set_producer(*this);
}

kernel::Next DepthUnit::work(kernel::Cycle now) {
  if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
  const DepthItem& d = in_.front();
  const kernel::Cycle cost = p_.depth_cost(d.covered);
  if (d.passed > 0) {
    if (!out_.can_push()) return kernel::wait_for_output(*this, out_);
    out_.push(LookupBatch{d.passed}, time_of(now + cost));
  }
  in_.pop();
  return in_.head_visible() ? busy_for(cost) : busy_then(cost, starved());
}

}  // namespace blursim::pipeline::timed
