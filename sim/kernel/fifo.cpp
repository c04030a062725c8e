#include "sim/kernel/fifo.hpp"

#include <algorithm>
#include <sstream>

#include "sim/kernel/stats.hpp"

namespace blursim::kernel {

FifoBase::FifoBase(Engine& engine, std::string name, const ClockDomain& clock, FifoConfig config)
    : Component(engine, std::move(name)),
      clock_(clock),
      config_(config),
      occupancy_since_(clock.next_edge(engine.now())) {
  if (config.depth == 0 || config.latency == 0 || config.bandwidth == 0) {
    std::ostringstream message;
    message << "fifo '" << this->name() << "': depth " << config.depth << ", latency "
            << config.latency << ", bandwidth " << config.bandwidth
            << ": all must be at least 1 (latency 0 would let a unit see an item in the instant "
               "it is pushed, making results depend on the order of same-cycle steps)";
    throw UsageError(message.str());
  }
  ready_.assign(config.depth, 0);
  occupancy_cycles_.assign(std::size_t{config.depth} + 1, 0);
}

void FifoBase::set_producer(Unit& unit) {
  if (producer_ != nullptr) {
    throw InternalError("fifo '" + name() + "': producer set twice ('" + producer_->name() +
                        "', then '" + unit.name() + "')");
  }
  producer_ = &unit;
  unit.outputs_.push_back(this);
}

void FifoBase::set_consumer(Unit& unit) {
  if (consumer_ != nullptr) {
    throw InternalError("fifo '" + name() + "': consumer set twice ('" + consumer_->name() +
                        "', then '" + unit.name() + "')");
  }
  consumer_ = &unit;
  unit.inputs_.push_back(this);
}

std::size_t FifoBase::max_occupancy() const {
  for (std::size_t v = occupancy_cycles_.size(); v-- > 0;) {
    if (occupancy_cycles_[v] != 0) return v;
  }
  return 0;
}

double FifoBase::mean_occupancy() const {
  std::uint64_t cycles = 0;
  double sum = 0.0;
  for (std::size_t v = 0; v < occupancy_cycles_.size(); ++v) {
    cycles += occupancy_cycles_[v];
    sum += static_cast<double>(v) * static_cast<double>(occupancy_cycles_[v]);
  }
  return cycles == 0 ? 0.0 : sum / static_cast<double>(cycles);
}

void FifoBase::settle(Time end) {
  occupancy_changes_at(clock_.next_edge(end));
}

void FifoBase::record_stats(stats::Registry& registry) const {
  registry.counter(name() + ".pushes", "items", "items pushed").add(pushes_);
  registry.counter(name() + ".pops", "items", "items popped").add(pops_);
  registry.counter(name() + ".max_occupancy", "items", "highest occupancy at the end of a cycle")
      .add(max_occupancy());
  registry.counter(name() + ".full_cycles", "cycles", "cycles with every slot taken")
      .add(occupancy_cycles_.back());
  // One bucket per occupancy up to 64 buckets; the summary's mean is exact either way.
  const std::size_t values = occupancy_cycles_.size();
  auto& histogram =
      registry.histogram(name() + ".occupancy", "items", "occupancy per cycle, time-weighted", 0.0,
                         static_cast<double>(values), std::min<std::size_t>(values, 64));
  for (std::size_t v = 0; v < values; ++v) {
    histogram.sample(static_cast<double>(v), occupancy_cycles_[v]);
  }
}

}  // namespace blursim::kernel
