#include "sim/pipeline/timed/shader_array.hpp"

#include <algorithm>
#include <utility>

#include "sim/pipeline/timed/round_robin.hpp"

namespace blursim::pipeline::timed {

using kernel::Cycle;
using kernel::Next;

ShaderArray::ShaderArray(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t,
                         const TimingParams& p, std::vector<kernel::Fifo<QuadItem>*> in,
                         std::vector<kernel::Fifo<Completion>*> done, kernel::Fifo<SetupJob>& jobs)
    : TimedUnit(e, "shader_array", c, t, Stage::shader_array),
      p_(p),
      in_(std::move(in)),
      done_(std::move(done)),
      jobs_(jobs),
      core_free_(p.shader_cores, 0) {
  jobs.set_consumer(*this);
  for (auto* f : in_) f->set_consumer(*this);
  for (auto* f : done_) f->set_producer(*this);
}

void ShaderArray::record_stats(stats::Registry& registry) const {
  Unit::record_stats(registry);
  const double total = static_cast<double>(total_cycles()) * static_cast<double>(p_.shader_cores);
  registry
      .value(name() + ".core_utilization", "1",
             "issue cycles of the quads shaded / (cores · cycles): the cores' mean occupancy "
             "(busy counts only cycles with every core occupied)")
      .set(total > 0 ? static_cast<double>(core_cycles_) / total : 0.0);
}

Next ShaderArray::work(Cycle now) {
  finishing_.retire_until(now);
  bool blocked_out = false, at_limit = false;
  for (Cycle& core : core_free_) {
    if (core > now) continue;
    if (jobs_.can_pop()) {  // an AAS setup: a core's time, no completion
      const SetupJob j = jobs_.pop();
      core = now + j.cycles;
      core_cycles_ += j.cycles;
      continue;
    }
    if (finishing_.size() >= p_.quads_in_flight) {
      at_limit = true;
      break;
    }
    kernel::Fifo<QuadItem>* src = next_ready(in_, next_input_);
    if (src == nullptr) break;
    kernel::Fifo<Completion>& done = *done_[src->front().unit];
    if (!done.can_push()) {
      blocked_out = true;
      break;
    }
    const QuadItem q = src->pop();
    core = now + q.cycles;
    core_cycles_ += q.cycles;
    const Cycle finished = now + q.cycles + p_.shader_latency;
    done.push(Completion{q.key, q.keyed}, time_of(finished));
    finishing_.add(finished);
  }
  Cycle next_free = kernel::kNoCycle;
  bool any_free = false;
  for (const Cycle core : core_free_) {
    if (core <= now)
      any_free = true;
    else
      next_free = std::min(next_free, core);
  }
  if (!any_free) return Next{kernel::State::busy, next_free, kernel::wake_never, 0};
  if (at_limit)
    return wait_until(kernel::State::blocked, finishing_.earliest(), kernel::wake_never);
  return blocked_out ? blocked() : starved();
}

}  // namespace blursim::pipeline::timed
