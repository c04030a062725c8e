// The event queue: a d-ary min-heap of small, trivially copyable events in a total order (time,
// then priority, then insertion sequence), so two runs that schedule the same events pop them in
// the same order on every compiler and standard library. An event names its target by pointer and
// carries two 32-bit words instead of a closure, so scheduling never allocates once the heap's
// vector has grown to the run's peak.
//
// Why a heap and not a calendar queue: a unit keeps at most one wake-up pending
// (sim/kernel/unit.hpp) so the queue holds about one event per unit, tens to hundreds, where a
// 4-ary heap is a few comparisons deep and a calendar queue's bucket bookkeeping buys nothing;
// bench_event_kernel measures the heap against std::priority_queue at 16 to 64k pending events.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/clock_domain.hpp"

namespace blursim::kernel {

// Lower runs first among events at the same time.
using Priority = std::uint16_t;

struct Event;

// What an event is delivered to. on_event returns false when the event was stale (superseded by a
// later reschedule) and did nothing, so the engine can count real and stale events apart.
class EventTarget {
 public:
  virtual ~EventTarget() = default;
  virtual bool on_event(const Event& event) = 0;
};

struct Event {
  Time time = 0;
  // priority << 48 | insertion sequence: one comparison orders both tie-breaks.
  std::uint64_t order = 0;
  EventTarget* target = nullptr;
  std::uint32_t tag = 0;   // what the target should do, by the target's own convention
  std::uint32_t data = 0;  // an argument (units use it for a reschedule generation)

  Priority priority() const { return static_cast<Priority>(order >> kSequenceBits); }
  std::uint64_t sequence() const { return order & kSequenceMask; }

  static constexpr unsigned kSequenceBits = 48;
  static constexpr std::uint64_t kSequenceMask = (std::uint64_t{1} << kSequenceBits) - 1;
};

inline bool runs_before(const Event& a, const Event& b) {
  return a.time < b.time || (a.time == b.time && a.order < b.order);
}

template <unsigned Arity>
class BasicEventQueue {
  static_assert(Arity >= 2, "a heap needs at least two children per node");

 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  // Events pushed so far: the next event's insertion sequence.
  std::uint64_t pushed() const { return sequence_; }
  void reserve(std::size_t n) { heap_.reserve(n); }

  void push(Time time, Priority priority, EventTarget* target, std::uint32_t tag = 0,
            std::uint32_t data = 0) {
    // 2^48 insertions is weeks of simulation at 10^8 events/s; past that the order would wrap.
    if (sequence_ > Event::kSequenceMask) throw InternalError("event queue: sequence exhausted");
    Event event{time, (std::uint64_t{priority} << Event::kSequenceBits) | sequence_++, target, tag,
                data};
    heap_.push_back(event);
    sift_up(heap_.size() - 1, event);
  }

  // The next event; the queue must not be empty.
  const Event& top() const { return heap_.front(); }

  Event pop() {
    const Event first = heap_.front();
    const Event last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) sift_down(0, last);
    return first;
  }

  // Drops every event for target (a target that is being destroyed), keeping the others' order.
  void remove_target(const EventTarget* target) {
    const auto gone = std::remove_if(heap_.begin(), heap_.end(),
                                     [target](const Event& e) { return e.target == target; });
    if (gone == heap_.end()) return;
    heap_.erase(gone, heap_.end());
    // Floyd's bottom-up heap construction: sift down every parent, the last first.
    for (std::size_t i = heap_.size() / Arity + 1; i-- > 0;) {
      if (i < heap_.size()) sift_down(i, heap_[i]);
    }
  }

 private:
  // Moves a hole instead of swapping: one copy per level. The event is taken by value because the
  // caller's may live in the heap, at a position the hole passes through.
  void sift_up(std::size_t i, const Event event) {
    while (i > 0) {
      const std::size_t parent = (i - 1) / Arity;
      if (!runs_before(event, heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = event;
  }

  void sift_down(std::size_t i, const Event event) {
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first_child = i * Arity + 1;
      if (first_child >= n) break;
      std::size_t best = first_child;
      const std::size_t end = std::min(first_child + Arity, n);
      for (std::size_t c = first_child + 1; c < end; ++c) {
        if (runs_before(heap_[c], heap_[best])) best = c;
      }
      if (!runs_before(heap_[best], event)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = event;
  }

  std::vector<Event> heap_;
  std::uint64_t sequence_ = 0;
};

// The kernel's queue; the arity is the fastest in bench_event_kernel at the kernel's queue sizes.
using EventQueue = BasicEventQueue<4>;

}  // namespace blursim::kernel
