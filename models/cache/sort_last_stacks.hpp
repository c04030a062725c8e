// Sort-last shading caches of several capacities at once: each raster unit's fully associative
// LRU caches of every capacity as one LruStack (lru_stack.hpp), the screen cut over the units as
// SortLastCaches cuts it. What a cache of one of the capacities, the level-th, would count is
// counters(level); a lookup's outcome there is LruStack::hit(access, level).
#pragma once

#include <cstdint>
#include <vector>

#include "models/cache/lru_stack.hpp"
#include "models/cache/sort_last_caches.hpp"

namespace blursim::cache {

class SortLastStacks {
 public:
  // `layout`'s units, tile_px and row_shift (its cache is not used); `capacities` as LruStack
  // takes them. Throws UsageError for a bad layout, as SortLastCaches does.
  SortLastStacks(const SortLastConfig& layout, const std::vector<std::uint32_t>& capacities);

  std::uint32_t unit_of(std::uint32_t px, std::uint32_t py) const {
    return sort_last_unit(layout_, px, py);
  }
  LruStack::Access access(std::uint32_t unit, const QuadKey& key) {
    return stacks_[unit].access(key);
  }
  std::uint32_t units() const { return layout_.units; }
  std::uint32_t slots() const { return stacks_.front().slots(); }
  const std::vector<std::uint32_t>& capacities() const { return stacks_.front().capacities(); }
  // The sum over units, for the caches of capacities()[level].
  MemoCacheCounters total_counters(std::uint32_t level) const;

 private:
  SortLastConfig layout_;
  std::vector<LruStack> stacks_;
};

}  // namespace blursim::cache
