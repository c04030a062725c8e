// The discrete-event engine: one event queue, the current time, and the components (units and
// FIFOs) whose time-weighted statistics it settles when a run stops. Nothing ticks: time jumps from
// one event to the next, so an idle stretch costs nothing however long it is.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/event_queue.hpp"

namespace blursim::stats {
class Registry;
}

namespace blursim::kernel {

class Engine;

// A unit or FIFO: something with a name whose statistics depend on how long it spent in each
// state, which the engine brings up to date at the end of a run.
class Component {
 public:
  Component(Engine& engine, std::string name);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  Engine& engine() const { return engine_; }

  // Accounts the time up to `end` (the state in force continues; a later run resumes from here).
  virtual void settle(Time end) = 0;
  // The time until which the component has committed to work without a further event (a unit
  // busy for its last cycles): a run that empties its queue ends no earlier.
  virtual Time committed_until() const { return 0; }
  // Registers this component's statistics under its name, a dotted prefix.
  virtual void record_stats(stats::Registry& registry) const = 0;

 private:
  Engine& engine_;
  std::string name_;
};

struct RunResult {
  Time end = 0;              // the limit if the run hit it, else the last event or committed work
  std::uint64_t events = 0;  // events popped in this run, stale ones included
  std::uint64_t stale_events = 0;  // of which superseded wake-ups that did nothing
  bool hit_limit = false;          // events remain after the limit
};

class Engine {
 public:
  Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // The time of the event being processed (or of the last one, between runs).
  Time now() const { return now_; }

  // Schedules an event; at must not be in the past (InternalError).
  void schedule(Time at, EventTarget& target, std::uint32_t tag = 0, std::uint32_t data = 0,
                Priority priority = 0) {
    if (at < now_) throw InternalError("event scheduled in the past");
    queue_.push(at, priority, &target, tag, data);
  }

  // Processes events in order until the queue is empty or the next event is later than limit,
  // then settles every component's statistics at the end time. May be called again to resume.
  RunResult run(Time limit = kNever);
  // As run, but without settling the components: for a driver that runs one long stretch in
  // many slices, where a pass over every component at each slice's end would cost more than
  // the slice. Each component's statistics come up to date at the next run (or its own step);
  // totals are those of an uninterrupted run, since a component accounts an interval once,
  // whenever it is closed.
  RunResult advance(Time limit);
  // Runs cycles [0, cycles) of domain: events up to the start of cycle `cycles`, inclusive.
  RunResult run_cycles(const ClockDomain& domain, Cycle cycles) {
    return run(domain.time_of(cycles));
  }

  // Totals over every run so far.
  Time end_time() const { return end_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t stale_events() const { return stale_; }
  std::size_t pending() const { return queue_.size(); }
  // The cycles of domain begun before the end time: the run's length in that clock.
  Cycle cycles(const ClockDomain& domain) const { return domain.next_edge(end_); }
  double frame_time_ms() const { return milliseconds(end_); }

  // Called with every event popped, before it is delivered (tests log runs with it).
  void set_observer(std::function<void(const Event&)> observer) { observer_ = std::move(observer); }

  // cycles.total (in reference's clock), frame_time_ms, kernel.events, kernel.stale_events, then
  // every component's statistics under its own name.
  void record_stats(stats::Registry& registry, const ClockDomain& reference) const;

  const std::vector<Component*>& components() const { return components_; }

 private:
  friend class Component;
  friend class Unit;
  void add(Component* component) { components_.push_back(component); }
  void remove(Component* component);
  void cancel_events_of(const EventTarget* target) { queue_.remove_target(target); }

  EventQueue queue_;
  Time now_ = 0;
  Time end_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t stale_ = 0;
  std::vector<Component*> components_;
  std::function<void(const Event&)> observer_;
};

}  // namespace blursim::kernel
