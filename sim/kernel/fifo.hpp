// Bounded FIFOs between units (ATTILA's channels, SST's links: the latency and the bandwidth
// belong to the FIFO, not to the units at its ends). A FIFO has its own clock domain, in whose
// cycles its latency and bandwidth count:
//   depth      slots; an item takes its slot from its push until its pop (in flight included);
//   latency    an item pushed during FIFO cycle k is visible at the head from cycle k + latency;
//   bandwidth  at most this many pushes, and this many pops, per FIFO cycle.
// Two-phase semantics make a run independent of the order of same-time steps: an item is never
// visible in the instant it is pushed (latency >= 1), and a slot freed by a pop is free for pushes
// only after the instant of the pop. So a FIFO of latency L and depth D sustains
// min(bandwidth, D / (L + 1)) items per cycle: a slot is busy L cycles in flight plus the cycle of
// its pop.
//
// Occupancy is accounted per FIFO cycle, weighted by time, when it changes (never per cycle): the
// occupancy after the last change in a cycle holds for that cycle and every cycle up to the next
// change.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/unit.hpp"

namespace blursim::kernel {

struct FifoConfig {
  std::uint32_t depth = 2;
  std::uint32_t latency = 1;
  std::uint32_t bandwidth = 1;
};

// Everything but the items: slots' visibility times, ports, occupancy, the units to notify.
class FifoBase : public Component {
 public:
  // Throws UsageError unless depth, latency and bandwidth are all at least 1.
  FifoBase(Engine& engine, std::string name, const ClockDomain& clock, FifoConfig config);

  const ClockDomain& clock() const { return clock_; }
  const FifoConfig& config() const { return config_; }

  // The units at the two ends; each may be set once. An unset end is notified of nothing.
  void set_producer(Unit& unit);
  void set_consumer(Unit& unit);
  Unit* producer() const { return producer_; }
  Unit* consumer() const { return consumer_; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // No slot for a push now (slots popped in this same instant are not free yet).
  bool full() const { return size_ + popped_now() >= config_.depth; }
  // A slot and a write port this cycle.
  bool can_push() const { return !full() && port_free(push_port_); }
  // The head item is visible now.
  bool head_visible() const { return size_ != 0 && ready_[head_] <= engine().now(); }
  // A visible head and a read port this cycle.
  bool can_pop() const { return head_visible() && port_free(pop_port_); }
  // When a port used up this cycle is free again: the start of the next FIFO cycle.
  Time next_cycle_time() const { return clock_.time_of(clock_.cycle_at(engine().now()) + 1); }
  // When the head becomes visible (kNever if empty).
  Time head_ready_time() const { return size_ == 0 ? kNever : ready_[head_]; }

  std::uint64_t pushes() const { return pushes_; }
  std::uint64_t pops() const { return pops_; }
  // The highest occupancy held at the end of a FIFO cycle, up to the last change or settle (a
  // push before a pop in the same instant does not count, so step order cannot change it).
  std::size_t max_occupancy() const;
  // FIFO cycles spent at each occupancy 0..depth, up to the last change or settle.
  const std::vector<std::uint64_t>& occupancy_cycles() const { return occupancy_cycles_; }
  double mean_occupancy() const;

  void settle(Time end) override;
  // <name>.pushes, .pops, .full_cycles, .occupancy (histogram over 0..depth, time-weighted).
  void record_stats(stats::Registry& registry) const override;

 protected:
  std::size_t head_slot() const { return head_; }
  // Bookkeeping of a push whose item the caller stores in slot index (returned); `produced_at`
  // (>= now) delays visibility for a unit's own latency: the FIFO latency counts from there.
  std::size_t begin_push(Time produced_at);
  // Bookkeeping of a pop; returns the slot the caller takes the item from.
  std::size_t begin_pop();

 private:
  friend class Unit;
  // For a unit about to wait: when this FIFO, as its input, will have a visible head without any
  // further push (an item in flight), or as its output a free slot without any further pop (a pop
  // in this instant); kNever if neither. Notifications of those changes may have come while the
  // unit was busy and ignored them, so a unit waits no longer than this.
  Time input_change_time() const {
    return size_ != 0 && ready_[head_] > engine().now() ? ready_[head_] : kNever;
  }
  Time output_change_time() const { return popped_now() != 0 ? engine().now() + 1 : kNever; }

  struct Port {
    Time cycle_end = 0;  // the end of the FIFO cycle in which `used` counts
    Cycle cycle = 0;
    std::uint32_t used = 0;
  };
  bool port_free(const Port& port) const {
    return engine().now() >= port.cycle_end || port.used < config_.bandwidth;
  }
  // Claims a port for this cycle; returns the FIFO cycle.
  Cycle use_port(Port& port);
  std::uint32_t popped_now() const {
    return last_pop_time_ == engine().now() ? popped_at_last_ : 0;
  }
  void occupancy_changes_at(Cycle c) {
    // A change in a FIFO cycle already settled (a run resumed after a limit that fell inside the
    // cycle) takes effect from the settled edge on.
    if (c <= occupancy_since_) return;
    occupancy_cycles_[size_] += c - occupancy_since_;
    occupancy_since_ = c;
  }

  const ClockDomain& clock_;
  FifoConfig config_;
  Unit* producer_ = nullptr;
  Unit* consumer_ = nullptr;
  std::vector<Time> ready_;  // per slot: when its item becomes visible
  Time last_ready_ = 0;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  Port push_port_;
  Port pop_port_;
  Time last_pop_time_ = kNever;
  std::uint32_t popped_at_last_ = 0;
  std::uint64_t pushes_ = 0;
  std::uint64_t pops_ = 0;
  std::vector<std::uint64_t> occupancy_cycles_;
  Cycle occupancy_since_ = 0;
};

// The items: T must be default-constructible and movable (slots are preallocated). The engine, the
// clock and the units at the ends must outlive the FIFO.
template <class T>
class Fifo : public FifoBase {
 public:
  Fifo(Engine& engine, std::string name, const ClockDomain& clock, FifoConfig config)
      : FifoBase(engine, std::move(name), clock, config), items_(config.depth) {}

  // Requires can_push() (InternalError otherwise: a unit must check before it pushes).
  void push(T item) { items_[begin_push(engine().now())] = std::move(item); }
  // Pushes an item that its unit finishes at `produced_at` (e.g. unit.time_of(now + latency)).
  void push(T item, Time produced_at) { items_[begin_push(produced_at)] = std::move(item); }

  // Requires head_visible().
  const T& front() const {
    if (!head_visible()) throw InternalError("fifo '" + name() + "': front() with no visible item");
    return items_[head_slot()];
  }
  // Requires can_pop().
  T pop() { return std::move(items_[begin_pop()]); }

 private:
  std::vector<T> items_;
};

inline std::size_t FifoBase::begin_push(Time produced_at) {
  if (!can_push()) {
    throw InternalError("fifo '" + name() + "': push without can_push() (" +
                        (full() ? "full" : "write port used up this cycle") + ")");
  }
  const Time now = engine().now();
  const Cycle k = use_port(push_port_);
  occupancy_changes_at(k);
  const Cycle from = produced_at <= now ? k : clock_.cycle_at(produced_at);
  // An item is never visible before the one ahead of it: first in, first out.
  const Time ready = std::max(clock_.time_of(from + config_.latency), last_ready_);
  last_ready_ = ready;
  std::size_t slot = head_ + size_;
  if (slot >= config_.depth) slot -= config_.depth;
  ready_[slot] = ready;
  ++size_;
  ++pushes_;
  if (consumer_ != nullptr) consumer_->notify(wake_on_input, ready);
  return slot;
}

inline std::size_t FifoBase::begin_pop() {
  if (!can_pop()) {
    throw InternalError("fifo '" + name() + "': pop without can_pop() (" +
                        (head_visible() ? "read port used up this cycle" : "no visible item") +
                        ")");
  }
  const Time now = engine().now();
  occupancy_changes_at(use_port(pop_port_));
  const std::size_t slot = head_;
  if (++head_ == config_.depth) head_ = 0;
  --size_;
  ++pops_;
  if (last_pop_time_ != now) {
    last_pop_time_ = now;
    popped_at_last_ = 0;
  }
  ++popped_at_last_;
  // The slot is free for pushes after this instant.
  if (producer_ != nullptr) producer_->notify(wake_on_output, now + 1);
  return slot;
}

inline Cycle FifoBase::use_port(Port& port) {
  const Time now = engine().now();
  if (now >= port.cycle_end) {
    port.cycle = clock_.cycle_at(now);
    port.cycle_end = clock_.time_of(port.cycle + 1);
    port.used = 0;
  }
  ++port.used;
  return port.cycle;
}

}  // namespace blursim::kernel
