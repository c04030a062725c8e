// Sort-last shading caches (MODEL.md §6): N raster units, each with its own memoization cache,
// and the screen cut into T×T-pixel tiles interleaved over the units:
//   unit = (tile_x + tile_y · row_shift) mod N,  tile = (px / T, py / T).
// With the default row_shift 1 every row is the previous one shifted by one unit, so for N >= 2
// horizontally and vertically adjacent tiles always belong to different units. A quad whose
// samples fall in tiles of two units is shaded by both: the cost of sort-last that this measures.
#pragma once

#include <cstdint>
#include <vector>

#include "models/cache/memo_cache.hpp"

namespace blursim::cache {

struct SortLastConfig {
  static constexpr std::uint32_t max_units = 1024;

  std::uint32_t units = 1;      // raster units, 1 .. max_units
  std::uint32_t tile_px = 8;    // tile side in pixels, >= 1
  std::uint32_t row_shift = 1;  // units by which each tile row is rotated
  MemoCacheConfig cache;        // every unit's cache; unit u's random seed is mixed with u
};

// The unit that owns pixel (px, py).
inline std::uint32_t sort_last_unit(const SortLastConfig& config, std::uint32_t px,
                                    std::uint32_t py) {
  // One unit (the default) owns every pixel: no divisions at every lookup.
  if (config.units == 1) return 0;
  const std::uint64_t tx = px / config.tile_px;
  const std::uint64_t ty = py / config.tile_px;
  return static_cast<std::uint32_t>((tx + ty * config.row_shift) % config.units);
}

// Throws UsageError for a bad unit count or tile size.
void validate_layout(const SortLastConfig& config);

class SortLastCaches {
 public:
  // Throws UsageError for a bad unit count, tile size or cache geometry.
  explicit SortLastCaches(const SortLastConfig& config);

  std::uint32_t unit_of(std::uint32_t px, std::uint32_t py) const {
    return sort_last_unit(config_, px, py);
  }
  // The lookup of a sample at pixel (px, py), in the cache of the unit that owns the pixel.
  Outcome lookup(std::uint32_t px, std::uint32_t py, const QuadKey& key) {
    return caches_[unit_of(px, py)].lookup(key);
  }

  std::uint32_t units() const { return config_.units; }
  MemoCache& unit_cache(std::uint32_t unit) { return caches_.at(unit); }
  const MemoCache& unit_cache(std::uint32_t unit) const { return caches_.at(unit); }
  // The sum over units.
  MemoCacheCounters total_counters() const;
  const SortLastConfig& config() const { return config_; }

 private:
  SortLastConfig config_;
  std::vector<MemoCache> caches_;
};

}  // namespace blursim::cache
