#include "sim/pipeline/timed/input_assembler.hpp"

#include "sim/kernel/stages.hpp"

namespace blursim::pipeline::timed {

InputAssembler::InputAssembler(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t,
                               Feed& feed, kernel::Fifo<TriItem>& out, std::uint32_t rate)
    : TimedUnit(e, "input_assembler", c, t, Stage::input_assembler),
      feed_(feed),
      out_(out),
      rate_(rate) {
  out.set_producer(*this);
}

kernel::Next InputAssembler::work(kernel::Cycle /*now*/) {
  std::uint32_t moved = 0;
  while (moved < rate_ && !feed_.triangles.empty() && out_.can_push()) {
    const TriRecord& t = feed_.triangles.front();
    out_.push(TriItem{t.setup_cost, t.spans, t.aas_job});
    feed_.triangles.pop_front();
    ++moved;
  }
  // Out of triangles: the trace has run dry (the driver never lets that happen mid-frame).
  if (moved == 0) return feed_.triangles.empty() ? starved() : kernel::wait_for_output(*this, out_);
  if (feed_.triangles.empty()) return busy_then(1, starved());
  if (out_.full()) return busy_then(1, blocked());
  return busy_for(1);
}

}  // namespace blursim::pipeline::timed
