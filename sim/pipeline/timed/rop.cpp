#include "sim/pipeline/timed/rop.hpp"

#include <algorithm>
#include <utility>

#include "sim/pipeline/timed/round_robin.hpp"

namespace blursim::pipeline::timed {

Rop::Rop(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t rate,
         std::vector<kernel::Fifo<Samples>*> in)
    : TimedUnit(e, "rop", c, t, Stage::rop), rate_(rate), in_(std::move(in)) {
  for (auto* f : in_) f->set_consumer(*this);
}

void Rop::record_samples(stats::Registry& registry) const {
  registry
      .counter("timing.rop_samples", "samples",
               "cycle mode: samples written by the ROP (= shading.lookups)")
      .add(samples_);
}

kernel::Next Rop::work(kernel::Cycle /*now*/) {
  std::uint32_t budget = rate_;
  while (budget > 0) {
    if (partial_ == 0) {
      kernel::Fifo<Samples>* src = next_ready(in_, next_input_);
      if (src == nullptr) break;
      partial_ = src->pop().n;
    }
    const std::uint32_t take = std::min(partial_, budget);
    partial_ -= take;
    budget -= take;
    samples_ += take;
  }
  if (budget == rate_) return starved();
  bool more = partial_ > 0;
  for (const auto* f : in_) more = more || f->head_visible();
  return more ? busy_for(1) : busy_then(1, starved());
}

}  // namespace blursim::pipeline::timed
