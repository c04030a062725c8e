#include "models/cache/sort_last_stacks.hpp"

namespace blursim::cache {

SortLastStacks::SortLastStacks(const SortLastConfig& layout,
                               const std::vector<std::uint32_t>& capacities)
    : layout_(layout) {
  validate_layout(layout);
  stacks_.reserve(layout.units);
  for (std::uint32_t u = 0; u < layout.units; ++u) stacks_.emplace_back(capacities);
}

MemoCacheCounters SortLastStacks::total_counters(std::uint32_t level) const {
  MemoCacheCounters total;
  for (const LruStack& s : stacks_) total += s.counters(level);
  return total;
}

}  // namespace blursim::cache
