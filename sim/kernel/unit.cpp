#include "sim/kernel/unit.hpp"

#include <algorithm>

#include "models/common/errors.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stats.hpp"

namespace blursim::kernel {

const char* state_name(State state) {
  switch (state) {
    case State::busy:
      return "busy";
    case State::starved:
      return "starved";
    case State::blocked:
      return "blocked";
  }
  return "unknown";
}

Unit::Unit(Engine& engine, std::string name, const ClockDomain& clock, Priority priority)
    : Component(engine, std::move(name)), clock_(clock), priority_(priority) {
  since_ = clock_.next_edge(engine.now());
  step_cycle_ = since_;
  wake_at(since_);
}

// A unit destroyed with a wake-up pending (a run stopped at its limit) must not be delivered to.
Unit::~Unit() {
  engine().cancel_events_of(this);
}

bool Unit::on_event(const Event& event) {
  if (event.data != generation_ || event.time != pending_time_) return false;
  const Cycle c = pending_cycle_;
  pending_cycle_ = kNoCycle;
  pending_time_ = kNever;
  charge_until(c);
  step_cycle_ = c;
  ++steps_;
  // Changes the unit makes to its own FIFOs during the step must not wake it: it knows.
  wake_on_ = wake_never;
  stepping_ = true;
  const Next next = step(c);
  stepping_ = false;
  state_ = next.state;
  wake_on_ = next.wake_on;
  busy_until_ = c + next.busy_first;
  Cycle at = next.at;
  if (at != kNoCycle && (at <= c || at < busy_until_)) {
    throw InternalError("unit '" + name() + "': step at cycle " + std::to_string(c) +
                        " asked to be stepped again at cycle " + std::to_string(at) +
                        (at <= c ? "; a wake-up must be later than the step"
                                 : "; a wake-up must not fall in the busy cycles before it"));
  }
  if (wake_on_ != wake_never) {
    // Changes land strictly after now, so this wake-up is later than c too.
    const Time change = earliest_change(wake_on_);
    if (change != kNever) at = std::min(at, std::max(clock_.next_edge(change), busy_until_));
  }
  if (at != kNoCycle) wake_at(at);
  return true;
}

Time Unit::earliest_change(std::uint8_t wake_on) const {
  Time t = kNever;
  if ((wake_on & wake_on_input) != 0) {
    for (const FifoBase* fifo : inputs_) t = std::min(t, fifo->input_change_time());
  }
  if ((wake_on & wake_on_output) != 0) {
    for (const FifoBase* fifo : outputs_) t = std::min(t, fifo->output_change_time());
  }
  return t;
}

void Unit::charge_until(Cycle c) {
  if (busy_until_ > since_) {
    const Cycle b = std::min(c, busy_until_);
    cycles_[static_cast<std::size_t>(State::busy)] += b - since_;
    since_ = b;
  }
  cycles_[static_cast<std::size_t>(state_)] += c - since_;
  since_ = c;
}

void Unit::settle(Time end) {
  const Cycle e = clock_.next_edge(end);
  if (e > since_) charge_until(e);
}

void Unit::record_stats(stats::Registry& registry) const {
  registry.counter(name() + ".busy", "cycles", "cycles doing work or committed to work")
      .add(busy_cycles());
  registry.counter(name() + ".starved", "cycles", "cycles waiting on input").add(starved_cycles());
  registry.counter(name() + ".blocked", "cycles", "cycles waiting on output space")
      .add(blocked_cycles());
  registry.value(name() + ".utilization", "1", "busy / (busy + starved + blocked)")
      .set(utilization());
}

}  // namespace blursim::kernel
