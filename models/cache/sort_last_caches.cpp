#include "models/cache/sort_last_caches.hpp"

#include <string>

#include "models/common/errors.hpp"
#include "models/common/split_mix64.hpp"

namespace blursim::cache {

void validate_layout(const SortLastConfig& config) {
  if (config.units < 1 || config.units > SortLastConfig::max_units) {
    throw UsageError("sort-last caches: units " + std::to_string(config.units) +
                     " must be between 1 and " + std::to_string(SortLastConfig::max_units));
  }
  if (config.tile_px < 1) {
    throw UsageError("sort-last caches: tile_px must be at least 1 pixel");
  }
}

SortLastCaches::SortLastCaches(const SortLastConfig& config) : config_(config) {
  validate_layout(config);
  caches_.reserve(config.units);
  for (std::uint32_t u = 0; u < config.units; ++u) {
    MemoCacheConfig c = config.cache;
    // Mixed rather than offset: SplitMix64 seeded with seed + k·gamma is the same sequence
    // shifted by k, which would make the units' random choices copies of each other.
    c.seed = splitmix64_mix(config.cache.seed + u);
    caches_.emplace_back(c);
  }
}

MemoCacheCounters SortLastCaches::total_counters() const {
  MemoCacheCounters total;
  for (const MemoCache& c : caches_) total += c.counters();
  return total;
}

}  // namespace blursim::cache
