#include "sim/kernel/engine.hpp"

#include <algorithm>

#include "sim/kernel/stats.hpp"

namespace blursim::kernel {

Component::Component(Engine& engine, std::string name) : engine_(engine), name_(std::move(name)) {
  engine_.add(this);
}

Component::~Component() {
  engine_.remove(this);
}

void Engine::remove(Component* component) {
  components_.erase(std::remove(components_.begin(), components_.end(), component),
                    components_.end());
}

RunResult Engine::run(Time limit) {
  const RunResult result = advance(limit);
  for (Component* component : components_) component->settle(end_);
  return result;
}

RunResult Engine::advance(Time limit) {
  RunResult result;
  while (!queue_.empty()) {
    if (queue_.top().time > limit) {
      result.hit_limit = true;
      break;
    }
    const Event event = queue_.pop();
    now_ = event.time;
    ++result.events;
    if (observer_) observer_(event);
    if (!event.target->on_event(event)) ++result.stale_events;
  }
  // A run cut short ends at the limit, so the components' time runs on to it; a finished run
  // ends when the last unit's committed busy cycles do.
  if (!result.hit_limit) {
    Time committed = 0;
    for (const Component* component : components_) {
      committed = std::max(committed, component->committed_until());
    }
    if (committed > limit) result.hit_limit = true;
    now_ = std::max(now_, std::min(committed, limit));
  }
  if (result.hit_limit) now_ = std::max(now_, limit);
  end_ = now_;
  events_ += result.events;
  stale_ += result.stale_events;
  result.end = end_;
  return result;
}

void Engine::record_stats(stats::Registry& registry, const ClockDomain& reference) const {
  registry
      .counter("cycles.total", "cycles", "cycles of the run in the " + reference.name() + " clock")
      .add(cycles(reference));
  registry.value("frame_time_ms", "ms", "simulated time of the run").set(frame_time_ms());
  registry.counter("kernel.events", "events", "events processed, stale ones included").add(events_);
  registry.counter("kernel.stale_events", "events", "superseded wake-ups skipped").add(stale_);
  for (const Component* component : components_) component->record_stats(registry);
}

}  // namespace blursim::kernel
