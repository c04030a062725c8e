#include "sim/pipeline/timed/mapper.hpp"

#include "models/common/errors.hpp"
#include "sim/kernel/stages.hpp"

namespace blursim::pipeline::timed {

using kernel::Cycle;
using kernel::Next;
using kernel::State;

Mapper::Mapper(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
               std::uint32_t unit, const TimingParams& p, Feed& feed, kernel::Fifo<LookupBatch>& in,
               kernel::Fifo<Completion>& done, kernel::Fifo<QuadItem>& to_shader,
               kernel::Fifo<Samples>& to_rop)
    : TimedUnit(e, unit_name(Stage::mapper, unit, units), c, t, Stage::mapper),
      p_(p),
      unit_(unit),
      lookups_(feed.lookups[unit]),
      in_(in),
      done_(done),
      to_shader_(to_shader),
      to_rop_(to_rop) {
  in.set_consumer(*this);
  done.set_consumer(*this);
  to_shader.set_producer(*this);
  to_rop.set_producer(*this);
  if (timeline_)
    hit_rate_counter_ =
        timeline_->add_counter("cache " + name().substr(6) + " hit rate", "hit_rate");
}

Next Mapper::work(Cycle now) {
  // One push to the ROP per cycle: hit samples, and the samples of each completed quad (its
  // miss and the hits that waited for it), hit_latency cycles later.
  const bool rop_ok = to_rop_.can_push();
  std::uint32_t samples = 0;
  while (rop_ok && done_.can_pop()) {
    const Completion c = done_.pop();
    ++samples;
    if (c.keyed) {
      Pending* const p = pending_quads_.find(c.key);
      if (!p) throw InternalError("timed mapper: completion of a quad not in flight");
      samples += p->waiting;
      p->waiting = 0;
      if (--p->shadings == 0) pending_quads_.erase(c.key);
    }
    --pending_;
  }
  while (in_.can_pop()) available_ += in_.pop().lookups;
  enum class Why { none, input, limit, output } why = Why::none;
  std::uint32_t moved = 0;
  while (moved < p_.mapper_rate) {
    if (available_ == 0) {
      why = Why::input;
      break;
    }
    const LookupRecord& l = lookups_.front();
    if (l.outcome == cache::Outcome::hit) {
      if (!rop_ok) {
        why = Why::output;
        break;
      }
      // A hit on a quad still being shaded: its sample waits for the quad's completion.
      Pending* const p = l.keyed ? pending_quads_.find(l.key) : nullptr;
      if (p) {
        ++p->waiting;
        ++hits_on_pending_;
      } else {
        ++samples;
      }
      ++window_hits_;
    } else {
      if (pending_ >= p_.pending_limit) {
        if (!limited_) ++limit_stalls_;
        limited_ = true;
        why = Why::limit;
        break;
      }
      if (!to_shader_.can_push()) {
        why = Why::output;
        break;
      }
      to_shader_.push(QuadItem{l.key, l.shader_cycles, unit_, l.keyed});
      if (l.keyed) ++pending_quads_[l.key].shadings;
      ++pending_;
    }
    limited_ = false;
    lookups_.pop_front();
    --available_;
    ++moved;
    if (timeline_ && ++window_lookups_ == kHitRateWindow) {
      timeline_->counter(hit_rate_counter_, now,
                         static_cast<double>(window_hits_) / static_cast<double>(kHitRateWindow));
      window_lookups_ = window_hits_ = 0;
    }
  }
  if (samples > 0) to_rop_.push(Samples{samples}, time_of(now + p_.hit_latency));
  // Waiting for lookups or completions (inputs), for a pending entry to free (a completion,
  // an input), or for space in an output.
  Next wait = starved();
  if (why == Why::limit) wait = Next{State::blocked, kernel::kNoCycle, kernel::wake_on_input, 0};
  if (why == Why::output) wait = blocked();
  if (moved == 0 && samples == 0) return wait;
  if (why == Why::none) return busy_for(1);
  return busy_then(1, wait);
}

}  // namespace blursim::pipeline::timed
