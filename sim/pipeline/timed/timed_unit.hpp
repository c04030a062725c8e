// The base of the timed pipeline's units: a kernel::Unit that reports its busy intervals and its
// FIFOs' occupancy to the timeline, if one is recorded, and knows its pipeline stage.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/unit.hpp"
#include "sim/pipeline/timed/timeline.hpp"
#include "sim/pipeline/timed/timing_params.hpp"

namespace blursim::pipeline::timed {

class TimedUnit : public kernel::Unit {
 public:
  // `name` without the "units." prefix of its statistics.
  TimedUnit(kernel::Engine& engine, const std::string& name, const kernel::ClockDomain& clock,
            Timeline* timeline, Stage stage)
      : Unit(engine, "units." + name, clock), timeline_(timeline), stage_(stage) {
    if (timeline_) track_ = timeline_->add_track(name);
  }
  Stage stage() const { return stage_; }
  // Reports the occupancy of `fifo` to the timeline counter `counter` at each step.
  void watch(const kernel::FifoBase& fifo, std::uint32_t counter) {
    watched_.emplace_back(&fifo, counter);
  }

 protected:
  // The unit's step; what step() adds is the timeline.
  virtual kernel::Next work(kernel::Cycle now) = 0;
  kernel::Next step(kernel::Cycle now) final {
    const kernel::Next next = work(now);
    if (timeline_) {
      if (next.busy_first > 0)
        timeline_->busy(track_, now, now + next.busy_first);
      else if (next.state == kernel::State::busy && next.at != kernel::kNoCycle)
        timeline_->busy(track_, now, next.at);
      for (const auto& [fifo, id] : watched_)
        timeline_->counter(id, now, static_cast<double>(fifo->size()));
    }
    return next;
  }
  Timeline* timeline_;

 private:
  Stage stage_;
  std::uint32_t track_ = 0;
  std::vector<std::pair<const kernel::FifoBase*, std::uint32_t>> watched_;
};

}  // namespace blursim::pipeline::timed
