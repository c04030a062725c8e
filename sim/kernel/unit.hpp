// The base of every timed unit: a clock domain, a step function the engine calls on the unit's
// clock edges, and busy / starved / blocked cycle accounting.
//
// Event skipping: a unit is stepped only when it asks to be (a timed wake-up it returns from step)
// or when a FIFO it waits on changes (an item becomes visible at an input, a slot frees at an
// output). Each step returns the state the unit is in until its next step, and the whole interval
// is charged to that state at once, so an idle gap of any length costs O(1) work. A unit has at
// most one wake-up pending; bringing it forward leaves the old event in the queue, where it is
// recognised as stale and skipped. A unit that starts to wait while a change it waits on is
// already in flight (an item pushed but not yet visible, a slot popped in this same instant) is
// woken when that change lands, so no wake-up is lost while the unit was busy.
//
// States: busy (it did work, or is committed to work until its wake-up), starved (waiting on input;
// a source that has emitted everything is starved too: its input, the trace, has run dry), blocked
// (waiting on output space). busy + starved + blocked = the run's cycles in the unit's clock.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/event_queue.hpp"

namespace blursim::kernel {

class FifoBase;

enum class State : std::uint8_t { busy = 0, starved = 1, blocked = 2 };
const char* state_name(State state);

// Which FIFO changes end a wait: items arriving at an input, space freeing at an output.
enum Wake : std::uint8_t { wake_never = 0, wake_on_input = 1, wake_on_output = 2, wake_on_any = 3 };

// What a step decides: the state until the next step, and when that is (a cycle, or kNoCycle to
// sleep until a FIFO change in wake_on). With busy_first > 0 the unit is first busy for that many
// cycles and wakes no earlier than their end: a unit that has just taken the last item it can
// take says so at once and saves the step that would find nothing to do.
struct Next {
  State state = State::starved;
  Cycle at = kNoCycle;
  std::uint8_t wake_on = wake_never;
  Cycle busy_first = 0;
};

class Unit : public EventTarget, public Component {
 public:
  // The unit is first stepped at the first edge of clock at or after the engine's current time.
  // The engine and the clock must outlive the unit.
  Unit(Engine& engine, std::string name, const ClockDomain& clock, Priority priority = 0);
  ~Unit() override;

  const ClockDomain& clock() const { return clock_; }
  Priority priority() const { return priority_; }
  State state() const { return state_; }

  // The cycle being stepped (during step), or the cycle in progress in this unit's clock.
  Cycle now() const { return stepping_ ? step_cycle_ : clock_.cycle_at(engine().now()); }
  // The start of cycle c in the common time base (what FIFOs are given).
  Time time_of(Cycle c) const { return clock_.time_of(c); }

  // Cycle accounting up to the last step or settle.
  Cycle busy_cycles() const { return cycles_[0]; }
  Cycle starved_cycles() const { return cycles_[1]; }
  Cycle blocked_cycles() const { return cycles_[2]; }
  Cycle total_cycles() const { return cycles_[0] + cycles_[1] + cycles_[2]; }
  double utilization() const {
    const Cycle total = total_cycles();
    return total == 0 ? 0.0 : static_cast<double>(busy_cycles()) / static_cast<double>(total);
  }
  std::uint64_t steps() const { return steps_; }

  // A FIFO change of `kind` that the unit can act on from time `at` (strictly after the change,
  // so no unit sees a change made in the same instant: results do not depend on the order in which
  // units at the same time are stepped). Wakes the unit at its first edge at or after `at` if it
  // waits on that kind and is not already due by then.
  void notify(Wake kind, Time at) {
    if ((wake_on_ & kind) == 0 || pending_time_ <= at) return;
    const Cycle c = std::max(clock_.next_edge(at), busy_until_);
    if (c < pending_cycle_) wake_at(c);
  }

  bool on_event(const Event& event) final;
  void settle(Time end) override;
  Time committed_until() const override { return clock_.time_of(busy_until_); }
  // <name>.busy, .starved, .blocked (cycles) and .utilization.
  void record_stats(stats::Registry& registry) const override;

 protected:
  // Does the work possible at cycle `now` and says what happens next, with one of the helpers.
  virtual Next step(Cycle now) = 0;

  // Busy for n >= 1 cycles from the step's cycle; FIFO changes do not interrupt it.
  Next busy_for(Cycle n) const { return {State::busy, step_cycle_ + n, wake_never, 0}; }
  // Busy for n cycles, then `after` (starved(), blocked(), done() or a wait_until no earlier than
  // the end of the n cycles) without a step in between.
  static Next busy_then(Cycle n, Next after) {
    after.busy_first = n;
    return after;
  }
  // Waiting on input until an input FIFO receives an item (that becomes visible).
  static Next starved() { return {State::starved, kNoCycle, wake_on_input, 0}; }
  // Waiting on output until an output FIFO frees a slot.
  static Next blocked() { return {State::blocked, kNoCycle, wake_on_output, 0}; }
  // Nothing more to do, ever (charged as starved); only a notification could wake it.
  static Next done() { return {State::starved, kNoCycle, wake_never, 0}; }
  // In `state` until cycle `at` (> now) at the latest, earlier if a FIFO change in wake_on comes.
  static Next wait_until(State state, Cycle at, std::uint8_t wake_on) {
    return {state, at, wake_on, 0};
  }

 private:
  friend class FifoBase;
  // The earliest change already in flight on the FIFOs a wait listens to (kNever if none).
  Time earliest_change(std::uint8_t wake_on) const;
  // Charges the cycles up to c: busy until busy_until_, then state_.
  void charge_until(Cycle c);

  void wake_at(Cycle c) {
    pending_cycle_ = c;
    pending_time_ = clock_.time_of(c);
    ++generation_;
    engine().schedule(pending_time_, *this, 0, generation_, priority_);
  }

  const ClockDomain& clock_;
  Priority priority_;
  State state_ = State::starved;
  std::uint8_t wake_on_ = wake_never;
  bool stepping_ = false;
  Cycle since_ = 0;       // the start of the interval not yet charged
  Cycle busy_until_ = 0;  // busy until this cycle, then state_
  Cycle step_cycle_ = 0;
  Cycle pending_cycle_ = kNoCycle;
  Time pending_time_ = kNever;
  std::uint32_t generation_ = 0;
  std::uint64_t steps_ = 0;
  std::array<Cycle, 3> cycles_{};
  std::vector<const FifoBase*> inputs_;   // FIFOs this unit consumes from
  std::vector<const FifoBase*> outputs_;  // FIFOs this unit produces into
};

}  // namespace blursim::kernel
