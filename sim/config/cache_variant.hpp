// Which runs can share one rasterization (run --variants, render_frame's CacheVariant): those
// that differ only in their memoization caches. A cache decides how often a quad is shaded, never
// what a sample covers or the colour a quad gets, so such runs see the same lookups in the same
// order and only their caches' statistics, heat maps and cache traces differ.
#pragma once

#include <string>

#include "sim/config/run_config.hpp"

namespace blursim::config {

// The keys a cache variant may change.
inline constexpr const char* kCacheVariantKeys[] = {"cache.capacity_quads", "cache.ways",
                                                    "cache.policy", "cache.across_frames"};

// Why `variant` cannot be shaded alongside `main` as a cache variant, or empty: it differs in a
// key other than kCacheVariantKeys (the first such line of the resolved configs is named), or the
// runs have no cache (shading.mode: supersample) or a timed model (timing.mode: cycle, whose
// stalls depend on the cache: one timed model per run).
std::string cache_variant_mismatch(const RunConfig& main, const RunConfig& variant);

}  // namespace blursim::config
